study: nojumps
variant: paper
command: bash scripts/reproduce.sh --store nojumps
configs: config/paper/table1.yaml (analysis.remove_jumps_threshold: 0.05)
stored_at_commit: 57b56fa9f52bc87d69293bf7066488d5badfb539
gelnet: gelnet 0.1.0 (commit 57b56fa9f52bc87d69293bf7066488d5badfb539)   # the binary of this call
relaxed_by: []   # gelnet_commit of the summaries
stored_utc: 2026-12-22T11:46:56Z
machine: 2 cores, AMD EPYC
relaxation_wall_seconds: 20563.5   # sum of runs.csv wall_seconds (the relaxations, including earlier resumed sessions)
this_invocation_seconds: 23   # wall time of this call for the study (0 when every network was done before)
networks_done: 22   # networks re-analysed (those of table1 with a network.h5; the others are skipped)
seeds: every network's seed is in runs.csv and its summary.yaml (derived from the config's seed)
