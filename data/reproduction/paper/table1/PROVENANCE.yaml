study: table1
variant: paper
configs: config/paper/table1.yaml
command: gelnet run config/paper/table1.yaml --out results/paper/table1 --tasks I   # one task at a time (relax.threads 2), realisation-major (r0 at every c, then r1, ...); the first six networks (c0 r0-r2, c0.2/0.4/0.495 r0) were relaxed in an earlier session
relaxed_by: [29e28191dbe47c29ec3c8edc04502d179e91a9f8, 4e2e0f9fa037d8309530f7188bd1bcfc662075b4, dc7ccd1db6f566932d2e8002a43164127fa49250]   # gelnet_commit of the summaries
threads: [2]   # relax.threads of the summaries
stored_utc: 2026-12-22T08:49:24Z
machine: 2 cores, AMD EPYC
relaxation_wall_seconds: 12410.9   # sum of the summaries' wall_seconds (one task at a time on the two cores, often beside other work)
networks_done: 15
seeds: every network's seed is in runs.csv and its summary.yaml (derived from the config's seed 2002)
