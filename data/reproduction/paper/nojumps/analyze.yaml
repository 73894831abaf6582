# gelnet analyze: the run re-analysed and the settings applied
source: "/work/main/results/paper/table1"
overrides: ["analysis.remove_jumps_threshold=0.05"]
networks_analysed: 22
networks_missing: 71
gelnet_version: 0.1.0
gelnet_commit: 57b56fa9f52bc87d69293bf7066488d5badfb539
