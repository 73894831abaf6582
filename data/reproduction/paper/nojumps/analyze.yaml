# gelnet analyze: the run re-analysed and the settings applied
source: "/work/main/results/paper/table1"
overrides: ["analysis.remove_jumps_threshold=0.05"]
networks_analysed: 14
networks_missing: 79
gelnet_version: 0.1.0
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
