# gelnet analyze: the run re-analysed and the settings applied
source: "/work/main/results/paper/table1"
overrides: ["analysis.remove_jumps_threshold=0.05"]
networks_analysed: 39
networks_missing: 54
gelnet_version: 0.1.0
gelnet_commit: a841be0eba77cdb8af98d27d25ca78f04407de75-dirty
