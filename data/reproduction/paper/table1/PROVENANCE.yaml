study: table1
variant: paper
configs: config/paper/table1.yaml
command: gelnet run config/paper/table1.yaml --out results/paper/table1 --tasks I   # one task at a time (relax.threads 2), realisation-major (realisation r of every concentration or size, then r + 1)
relaxed_by:   # gelnet_commit of the summaries: networks
  29e28191dbe47c29ec3c8edc04502d179e91a9f8: 3
  4e2e0f9fa037d8309530f7188bd1bcfc662075b4: 3
  5792769752789a622e8f5418b110249930b10b3e: 31
  dc7ccd1db6f566932d2e8002a43164127fa49250: 10
builds: dc7ccd1 and earlier: paper_lbfgs's vector work single-threaded, one pass per operation; 5792769 and later: the fused threaded passes (docs/performance.md, "paper_lbfgs vector work"); the same algorithm, other rounding
threads: [2]   # relax.threads of the summaries
stored_utc: 2026-12-22T16:02:35Z
stored_by: gelnet 0.1.0 (commit 5792769752789a622e8f5418b110249930b10b3e)
machine: 2 cores, AMD EPYC
relaxation_wall_seconds: 28495.1   # sum of the summaries' wall_seconds; one task at a time on the two cores, often beside other work (builds, tests, benchmarks), so these are upper bounds
networks_done: 47
seeds: every network's seed is in runs.csv and its summary.yaml (derived from the config's seed)
note: the first six networks (c0 r0-r2, c0.2/0.4/0.495 r0) were relaxed in an earlier session (commits 4e2e0f9, 29e2819); their surface.csv and network.h5 were not kept
