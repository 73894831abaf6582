study: layers
variant: reduced
command: bash scripts/reproduce.sh --reduced --store layers
configs: config/paper/layers.yaml (layers/converged: --set relax.minimizer=preconditioned_lbfgs)
stored_at_commit: e0f681f360b73300cbbc21cecd6669684f191c95
gelnet: gelnet 0.1.0 (commit 9635873a994d7fadcd43eecd670d5f8772b356ae-dirty)
stored_utc: 2026-12-17T14:23:32Z
machine: 2 cores, AMD EPYC
relaxation_wall_seconds: 698.8   # sum of runs.csv wall_seconds (the relaxations, including earlier resumed sessions)
this_invocation_seconds: 0   # wall time of this call for the study (0 when every network was done before)
networks_done: 4   # networks with a summary.yaml (a study still running or cut short has fewer than its config asks for)
seeds: every network's seed is in runs.csv and its summary.yaml (derived from the config's seed)
