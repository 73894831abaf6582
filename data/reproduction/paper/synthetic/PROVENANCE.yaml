study: synthetic
variant: paper
command: bash scripts/reproduce.sh --store synthetic
configs: config/paper/synthetic.yaml
stored_at_commit: c1251461db6b901c2f2b64bb40830e37efc089a4
gelnet: gelnet 0.1.0 (commit 5792769752789a622e8f5418b110249930b10b3e)   # the binary of this call
relaxed_by: []   # gelnet_commit of the summaries
stored_utc: 2026-12-22T09:05:52Z
machine: 2 cores, AMD EPYC
relaxation_wall_seconds: 0.0   # sum of runs.csv wall_seconds (the relaxations, including earlier resumed sessions)
this_invocation_seconds: 5   # wall time of this call for the study (0 when every network was done before)
networks_done: 0   # networks with a summary.yaml (a study still running or cut short has fewer than its config asks for)
seeds: every network's seed is in runs.csv and its summary.yaml (derived from the config's seed)
