command: bash benchmarks/studies/protocol_study.sh OUT 128x96 --store
env: REALIZATIONS=8 CONCENTRATIONS=0.1,0.3,0.45,0.495 MAX_WALL=900 THREADS=1
config: config/default.yaml (seed 12345) with the overrides of the script
stored_at_commit: 68bf141287a7e7f219a82f6fd3fcab18812eba6a
gelnet: gelnet 0.1.0 (commit 9690c90dd8095018f09103931689ed01bf09e1a4)
stored_utc: 2026-12-17T14:41:57Z
machine: 2 cores, AMD EPYC, shared with other jobs
this_invocation_seconds: 992   # 0-few when the runs were done before
paper_relaxation_wall_seconds: 197.0
paper_converged_relaxation_wall_seconds: 785.7
reference_networks: data/relax_vacancies/paired_128x96_networks.csv (fused_lbfgs, floor_0.1_floppy_shift_1e-2 = preconditioned_lbfgs defaults)
