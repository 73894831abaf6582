study: table1
variant: paper
command: bash scripts/reproduce.sh --store table1
configs: config/paper/table1.yaml
stored_at_commit: 29e28191dbe47c29ec3c8edc04502d179e91a9f8
gelnet: gelnet 0.1.0 (commit 29e28191dbe47c29ec3c8edc04502d179e91a9f8)   # the binary of this call
relaxed_by: [29e28191dbe47c29ec3c8edc04502d179e91a9f8,4e2e0f9fa037d8309530f7188bd1bcfc662075b4]   # gelnet_commit of the summaries
stored_utc: 2026-12-17T19:13:15Z
machine: 2 cores, AMD EPYC
relaxation_wall_seconds: 5177.2   # sum of runs.csv wall_seconds (the relaxations, including earlier resumed sessions)
this_invocation_seconds: 0   # wall time of this call for the study (0 when every network was done before)
networks_done: 6   # networks with a summary.yaml (a study still running or cut short has fewer than its config asks for)
seeds: every network's seed is in runs.csv and its summary.yaml (derived from the config's seed)
