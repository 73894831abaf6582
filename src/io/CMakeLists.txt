# The file formats (io layer), below the experiment layer: each format one
# reader and one writer over the lower layers' own types (Network,
# RelaxSummary/RelaxCheckpoint, the analysis results, HeightImage), so that
# the CLI, the experiment layer and the Python package share them.
#   files           atomic writes, locks, checksums, InputFileError
#   network_file    network.h5 (HDF5)
#   summary_file    summary.yaml, runs.csv, trace.csv (yaml-cpp reads
#                   summary.yaml back)
#   checkpoint_file checkpoint.bin
#   analysis_files  the analysis CSVs (surface, width, correlation, hurst,
#                   bulk, profile, ensembles, tables) and profile CSVs
#   image_file      height images: .gwy, .npy, text matrices
#   gwyddion        Gwyddion's libraries: .gwy and its tip morphology
add_library(gelnet_io
  analysis_files.cc
  checkpoint_file.cc
  files.cc
  gwyddion.cc
  image_file.cc
  network_file.cc
  summary_file.cc)
target_link_libraries(gelnet_io
  PUBLIC gelnet_analysis gelnet_relax gelnet_network gelnet_version
  PRIVATE yaml-cpp ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
target_include_directories(gelnet_io PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(gelnet_io PRIVATE ${HDF5_DEFINITIONS})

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
target_link_libraries(gelnet_io PRIVATE
  ${GWYPROCESS_LIBRARY} ${GWYDDION_LIBRARY} ${GELNET_GLIB_LINK_LIBRARIES})
