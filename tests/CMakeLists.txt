include(GoogleTest)

# One test binary per module; each links the library it tests.
# Suites whose name contains "Statistical" are long sampling checks: they get
# the label "statistical" (CI runs every label; `ctest -L unit` skips them).
function(gelnet_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-*Statistical*"
                       PROPERTIES LABELS "${ARG_LABELS}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "*Statistical*"
                       PROPERTIES LABELS "statistical")
endfunction()

gelnet_add_test(random_test LIBS gelnet_network LABELS unit)
gelnet_add_test(network_test LIBS gelnet_network LABELS unit)
gelnet_add_test(vacancies_test LIBS gelnet_network LABELS unit)
gelnet_add_test(energy_test LIBS gelnet_relax Ceres::ceres LABELS unit)
gelnet_add_test(relaxer_test LIBS gelnet_relax LABELS unit)
gelnet_add_test(surface_test LIBS gelnet_analysis LABELS unit)
gelnet_add_test(bulk_test LIBS gelnet_analysis LABELS unit)
gelnet_add_test(scaling_test LIBS gelnet_analysis LABELS unit)
gelnet_add_test(synthetic_test LIBS gelnet_analysis LABELS unit)
gelnet_add_test(analysis_test LIBS gelnet_analysis LABELS unit)
gelnet_add_test(config_test LIBS gelnet_experiment LABELS unit)
gelnet_add_test(io_test LIBS gelnet_experiment LABELS unit)

# The command line end to end: exit codes, nothing written on bad input,
# outputs that load in Python.
add_test(NAME cli.end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:gelnet>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.end_to_end PROPERTIES LABELS "cli" TIMEOUT 600)
