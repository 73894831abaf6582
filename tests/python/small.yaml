# The network of tests/python/test_relax.py: gelnet.Network(lx=16, ly=12,
# vacancy_concentration=0.1, seed=12), one realisation, relaxed on one
# thread by gelnet run for the bit-for-bit comparison with gelnet.relax.
name: small
seed: 12
network:
  lx: 16
  ly: 12
  vacancy_concentrations: 0.1
relax:
  threads: 1
  quiet: true
analysis:
  enabled: false
