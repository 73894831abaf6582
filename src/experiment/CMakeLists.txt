add_library(gelnet_experiment
  analysis_files.cc
  analyze.cc
  compare.cc
  config.cc
  files.cc
  network_file.cc
  runner.cc
  summary_file.cc
  synthetic_study.cc)
target_link_libraries(gelnet_experiment
  PUBLIC gelnet_analysis gelnet_relax gelnet_network
  PRIVATE yaml-cpp ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
target_include_directories(gelnet_experiment PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(gelnet_experiment PRIVATE ${HDF5_DEFINITIONS})
