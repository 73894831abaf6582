# gelnet synthetic: the options of this study and what it inserted
hurst: 0.75
levels: 12
samples-per-unit: 64
jump-density: 0.1
jump-size: 1
realizations: 10
seed: 1
q: 0.5,1,1.5,2,2.5,3,3.5,4
jumps_inserted: 4198
gelnet_version: 0.1.0
gelnet_commit: 5792769752789a622e8f5418b110249930b10b3e
