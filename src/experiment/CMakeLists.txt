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
  gwyddion.cc
  image_file.cc
  jobs.cc
  network_file.cc
  runner.cc
  summary_file.cc
  synthetic_study.cc
  tasks.cc
  tip_sweep.cc
  ${GELNET_VERSION_SOURCE})
add_dependencies(gelnet_experiment gelnet_version_source)
target_link_libraries(gelnet_experiment
  PUBLIC gelnet_analysis gelnet_relax gelnet_network
  PRIVATE yaml-cpp ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
target_include_directories(gelnet_experiment PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(gelnet_experiment PRIVATE ${HDF5_DEFINITIONS})

# Gwyddion and GLib: only gwyddion.cc sees their headers (as system headers,
# so that their warnings are not ours).
set(GELNET_GWYDDION_INCLUDES ${GWYDDION_INCLUDE_DIR} ${GWYDDION_CONFIG_INCLUDE_DIR}
    ${GELNET_GLIB_INCLUDE_DIRS})
list(REMOVE_DUPLICATES GELNET_GWYDDION_INCLUDES)
set(GELNET_GWYDDION_FLAGS "")
foreach(directory ${GELNET_GWYDDION_INCLUDES})
  list(APPEND GELNET_GWYDDION_FLAGS -isystem ${directory})
endforeach()
set_source_files_properties(gwyddion.cc PROPERTIES
  COMPILE_OPTIONS "${GELNET_GWYDDION_FLAGS};${GELNET_GLIB_CFLAGS_OTHER}")
target_link_libraries(gelnet_experiment PRIVATE
  ${GWYPROCESS_LIBRARY} ${GWYDDION_LIBRARY} ${GELNET_GLIB_LINK_LIBRARIES})
