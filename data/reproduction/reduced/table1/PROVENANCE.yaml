study: table1
variant: reduced
command: bash scripts/reproduce.sh --reduced --store table1
configs: config/paper/table1_reduced.yaml
stored_at_commit: f3015ea12cb5f317344ae88533d461d059033bd3
gelnet: gelnet 0.1.0 (commit 4e2e0f9fa037d8309530f7188bd1bcfc662075b4)   # the binary of this call
relaxed_by: [9690c90dd8095018f09103931689ed01bf09e1a4]   # gelnet_commit of the summaries
stored_utc: 2026-12-17T15:10:06Z
machine: 2 cores, AMD EPYC
relaxation_wall_seconds: 2644.9   # sum of runs.csv wall_seconds (the relaxations, including earlier resumed sessions)
this_invocation_seconds: 0   # wall time of this call for the study (0 when every network was done before)
networks_done: 93   # networks with a summary.yaml (a study still running or cut short has fewer than its config asks for)
seeds: every network's seed is in runs.csv and its summary.yaml (derived from the config's seed)
