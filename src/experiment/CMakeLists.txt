# version.cc is written at every build by cmake/write_version.cmake (the
# commit the binary is built from; rewritten only when it changes).
set(GELNET_VERSION_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/version.cc)
add_custom_target(gelnet_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${GELNET_VERSION_SOURCE} -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${GELNET_VERSION_SOURCE}
  COMMENT "gelnet version from git")

add_library(gelnet_experiment
  analysis_files.cc
  analyze.cc
  checkpoint_file.cc
  collect.cc
  compare.cc
  config.cc
  files.cc
  jobs.cc
  network_file.cc
  runner.cc
  summary_file.cc
  synthetic_study.cc
  tasks.cc
  ${GELNET_VERSION_SOURCE})
add_dependencies(gelnet_experiment gelnet_version_source)
target_link_libraries(gelnet_experiment
  PUBLIC gelnet_analysis gelnet_relax gelnet_network
  PRIVATE yaml-cpp ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
target_include_directories(gelnet_experiment PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(gelnet_experiment PRIVATE ${HDF5_DEFINITIONS})
