command: bash benchmarks/studies/protocol_study.sh OUT 64x48 --store
env: REALIZATIONS=16 CONCENTRATIONS=0,0.1,0.2,0.3,0.4,0.45,0.47,0.49,0.495 MAX_WALL=900 THREADS=1
config: config/default.yaml (seed 12345) with the overrides of the script
stored_at_commit: fb7b570339632d99406ee1dcd1d66b35cafccab7
gelnet: gelnet 0.1.0 (commit 9690c90dd8095018f09103931689ed01bf09e1a4)
stored_utc: 2026-12-17T14:07:48Z
machine: 2 cores, AMD EPYC, shared with other jobs
this_invocation_seconds: 21   # 0-few when the runs were done before
paper_relaxation_wall_seconds: 143.5
paper_converged_relaxation_wall_seconds: 549.7
reference_networks: data/relax_vacancies/paired_64x48_networks.csv (fused_lbfgs, floor_0.1_floppy_shift_1e-2 = preconditioned_lbfgs defaults)
