# Header-only helpers every layer may use (no dependencies beyond the
# standard library): the option descriptors of util/option_table.h and the
# clock of util/clock.h.
add_library(gelnet_util INTERFACE)
target_include_directories(gelnet_util INTERFACE ${PROJECT_SOURCE_DIR}/src)
