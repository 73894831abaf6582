study: bulk
variant: reduced
command: bash scripts/reproduce.sh --reduced --store bulk
configs: config/paper/bulk_reduced.yaml
stored_at_commit: 2ac977c142419c603c23660110a54841935add4a
gelnet: gelnet 0.1.0 (commit bd7a687444cfef5cef2155943bfe4009f917b79f-dirty)   # the binary of this call
relaxed_by: [68c9cb0fc1628df28407c8c3a30aaefb209329b3]   # gelnet_commit of the summaries
stored_utc: 2026-12-17T18:12:52Z
machine: 2 cores, AMD EPYC
relaxation_wall_seconds: 2338.7   # sum of runs.csv wall_seconds (the relaxations, including earlier resumed sessions)
this_invocation_seconds: 0   # wall time of this call for the study (0 when every network was done before)
networks_done: 8   # networks with a summary.yaml (a study still running or cut short has fewer than its config asks for)
seeds: every network's seed is in runs.csv and its summary.yaml (derived from the config's seed)
