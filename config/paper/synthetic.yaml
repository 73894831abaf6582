# The paper's Fig. 8(a): self-affine Voss profiles (H = 0.75) joined by unit
# segments, analysed as they are and with vertical jumps inserted, q = 0.5 to
# 4 in steps of 0.5 as in the paper. Not a `gelnet run` config: each key is
# the `gelnet synthetic` option of the same name (scripts/reproduce.sh
# passes them on). A few seconds.
hurst: 0.75
levels: 12
samples-per-unit: 64
jump-density: 0.1
jump-size: 1
realizations: 10
seed: 1
q: 0.5,1,1.5,2,2.5,3,3.5,4
