# Header-only helpers every layer may use (no dependencies beyond the
# standard library): the option descriptors of util/option_table.h and the
# clock of util/clock.h.
add_library(gelnet_util INTERFACE)
target_include_directories(gelnet_util INTERFACE ${PROJECT_SOURCE_DIR}/src)

# util/version.h: the version and commit recorded with every result.
# version.cc is written at every build by cmake/write_version.cmake (the
# commit the binary is built from; rewritten only when it changes).
set(GELNET_VERSION_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/version.cc)
add_custom_target(gelnet_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${GELNET_VERSION_SOURCE} -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${GELNET_VERSION_SOURCE}
  COMMENT "gelnet version from git")
add_library(gelnet_version STATIC ${GELNET_VERSION_SOURCE})
add_dependencies(gelnet_version gelnet_version_source)
target_link_libraries(gelnet_version PUBLIC gelnet_util)
