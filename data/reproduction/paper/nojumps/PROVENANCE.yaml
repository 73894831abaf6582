study: nojumps
variant: paper
command: bash scripts/reproduce.sh --store nojumps
configs: config/paper/table1.yaml (analysis.remove_jumps_threshold: 0.05)
stored_at_commit: 864d8f392e6694d50d2a3003246da0c0e49ba811
gelnet: gelnet 0.1.0 (commit a841be0eba77cdb8af98d27d25ca78f04407de75-dirty)   # the binary of this call
relaxed_by: []   # gelnet_commit of the summaries
stored_utc: 2026-12-22T14:31:16Z
machine: 2 cores, AMD EPYC
relaxation_wall_seconds: 26442.3   # sum of runs.csv wall_seconds (the relaxations, including earlier resumed sessions)
this_invocation_seconds: 36   # wall time of this call for the study (0 when every network was done before)
networks_done: 39   # networks re-analysed (those of table1 with a network.h5; the others are skipped)
seeds: every network's seed is in runs.csv and its summary.yaml (derived from the config's seed)
