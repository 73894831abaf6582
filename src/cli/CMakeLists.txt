add_executable(gelnet main.cc)
target_link_libraries(gelnet PRIVATE gelnet_experiment CLI11::CLI11)
set_target_properties(gelnet PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
