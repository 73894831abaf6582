study: nojumps
variant: paper
command: bash scripts/reproduce.sh --store nojumps
configs: config/paper/table1.yaml (analysis.remove_jumps_threshold: 0.05)
stored_at_commit: 8e021ccde4c15ef262cad3c8d8352c5d6252539e
gelnet: gelnet 0.1.0 (commit 5792769752789a622e8f5418b110249930b10b3e)   # the binary of this call
relaxed_by: []   # gelnet_commit of the summaries
stored_utc: 2026-12-22T10:19:34Z
machine: 2 cores, AMD EPYC
relaxation_wall_seconds: 15131.9   # sum of runs.csv wall_seconds (the relaxations, including earlier resumed sessions)
this_invocation_seconds: 6   # wall time of this call for the study (0 when every network was done before)
networks_done: 14   # networks re-analysed (those of table1 with a network.h5; the others are skipped)
seeds: every network's seed is in runs.csv and its summary.yaml (derived from the config's seed)
