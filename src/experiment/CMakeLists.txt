# The experiment layer: the configuration (YAML -> Options, validated; only
# config.cc sees yaml-cpp here) and the orchestration over it: tasks, the
# runner, jobs, collect, compare, analyze, tip sweeps, the synthetic study.
# Files are read and written through gelnet_io.
add_library(gelnet_experiment
  analyze.cc
  collect.cc
  compare.cc
  config.cc
  jobs.cc
  runner.cc
  synthetic_study.cc
  tasks.cc
  tip_sweep.cc)
target_link_libraries(gelnet_experiment
  PUBLIC gelnet_io gelnet_analysis gelnet_relax gelnet_network
  PRIVATE yaml-cpp)
