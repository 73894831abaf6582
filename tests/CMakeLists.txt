include(GoogleTest)

# One test binary per module; each links the library it tests.
# Suites whose name contains "Statistical" are long sampling checks: they get
# the label "statistical" (CI runs every label; `ctest -L unit` skips them).
# THREADED marks the binaries whose tests run more than one thread
# (ThreadPool, Ceres num_threads > 1). The targets unit_tests and
# threaded_tests build only the test binaries, all or the THREADED ones:
# scripts/test.sh runs `ctest -L unit` under ASan+UBSan on the first and under
# TSan on the second (the binaries not built there have no tests, only
# unlabelled <name>_NOT_BUILT placeholders, which -L unit skips). A label
# "threaded" would need a list-valued LABELS, which gtest_discover_tests
# (CMake 3.25) splits into separate arguments.
add_custom_target(unit_tests)
add_custom_target(threaded_tests)
function(gelnet_add_test name)
  cmake_parse_arguments(ARG "THREADED" "" "LIBS;LABELS" ${ARGN})
  add_executable(${name} ${name}.cc)
  add_dependencies(unit_tests ${name})
  if(ARG_THREADED)
    add_dependencies(threaded_tests ${name})
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-*Statistical*"
                       PROPERTIES LABELS "${ARG_LABELS}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "*Statistical*"
                       PROPERTIES LABELS "statistical")
endfunction()

gelnet_add_test(random_test LIBS gelnet_network LABELS unit)
gelnet_add_test(network_test LIBS gelnet_network LABELS unit)
gelnet_add_test(vacancies_test LIBS gelnet_network LABELS unit)
gelnet_add_test(rigidity_test LIBS gelnet_network Eigen3::Eigen LABELS unit)
gelnet_add_test(energy_test THREADED LIBS gelnet_relax Ceres::ceres LABELS unit)
gelnet_add_test(relaxer_test THREADED LIBS gelnet_relax Ceres::ceres LABELS unit)
gelnet_add_test(preconditioner_test THREADED LIBS gelnet_relax Eigen3::Eigen LABELS unit)
gelnet_add_test(thread_pool_test THREADED LIBS gelnet_relax LABELS unit)
gelnet_add_test(surface_test LIBS gelnet_analysis LABELS unit)
gelnet_add_test(bulk_test LIBS gelnet_analysis LABELS unit)
gelnet_add_test(scaling_test LIBS gelnet_analysis LABELS unit)
gelnet_add_test(synthetic_test LIBS gelnet_analysis LABELS unit)
gelnet_add_test(analysis_test LIBS gelnet_analysis LABELS unit)
gelnet_add_test(tip_test LIBS gelnet_analysis LABELS unit)
gelnet_add_test(image_test LIBS gelnet_analysis LABELS unit)
gelnet_add_test(config_test LIBS gelnet_experiment LABELS unit)
gelnet_add_test(io_test LIBS gelnet_experiment LABELS unit)
gelnet_add_test(tasks_test LIBS gelnet_experiment LABELS unit)
gelnet_add_test(image_file_test LIBS gelnet_experiment LABELS unit)

# The command line end to end: exit codes, nothing written on bad input,
# outputs that load in Python.
add_test(NAME cli.end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:gelnet>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.end_to_end PROPERTIES LABELS "cli" TIMEOUT 600)

# A 3D experiment (config/three_d.yaml) end to end: surface.npy and
# surface.gwy, network.h5 with z, the analysis along x and y, the jackknife
# ensembles, collect and analyze, and the refused 2D keys and minimisers.
# About half a minute.
add_test(NAME cli.three_d
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/three_d_test.sh $<TARGET_FILE:gelnet>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.three_d PROPERTIES LABELS "cli" TIMEOUT 600)

# The Slurm job scripts (scripts/slurm/) on a real one-node Slurm started on
# localhost (installed from Debian when missing; needs root): an array sweep
# plus collect equals a local run bit for bit, and an element cancelled and
# requeued mid-relaxation finishes from its checkpoint. About a minute.
add_test(NAME slurm.job_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:gelnet>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm.job_array PROPERTIES LABELS "slurm" TIMEOUT 900
                     RUN_SERIAL TRUE)

# Regression against stored results: the fixed experiment config/regression.yaml
# (32 x 24, seed 2002, c = 0 and 0.3, 2 realisations, 1 thread), once with the
# reference minimiser lbfgs, once with the default preconditioned_lbfgs and once
# with the paper's protocol paper_lbfgs, must
# reproduce every numeric cell of hurst_table.csv, saturation.csv and
# crossover.csv stored in data/regression/<minimizer>/ (written, with their
# PROVENANCE.yaml, by scripts/regenerate_regression.sh, which runs the same
# command).
#
# Tolerance |new - stored| <= 1e-9 + 1e-9 |stored|. On one thread the run is
# deterministic: the same binary reproduces the stored tables bit for bit, so
# any real change (network recipe, minimiser, analysis) shows up far above
# 1e-9 (the two minimisers, for instance, stop in different minima and their
# c = 0 exponents differ by up to 0.24). Not zero, so that a harmless change
# of the last bits of a printed value (e.g. a reordered sum in the analysis)
# does not fail; but no tolerance makes the test portable across builds that
# round differently, because rounding differences in a relaxation converged
# to max force 1e-6 are not damped but amplified. Measured on this commit's
# source (stored tables: GCC 12, -O3, x86-64 baseline):
#   -O2 build: all three tables bit-identical;
#   -O3 -march=native (FMA, AVX-512): networks identical (same initial
#     energies), but final energies differ by 2e-12..6e-5 relative; at c = 0
#     the exponents move by <= 1.7e-6 (the force tolerance), at c = 0.3 one
#     realisation per minimiser falls into another local minimum (energy
#     23.9141 -> 23.9128) and H_q moves by up to 0.017, crossovers by 0.14.
# So a failure means a real change or a build that rounds differently
# (compiler, -march/FMA contraction, libm, BLAS/LAPACK under CHOLMOD): rerun
# scripts/regenerate_regression.sh on the stored commit with that build to
# tell which. The stored tables pin the code for one build, not the physics.
foreach(minimizer lbfgs preconditioned_lbfgs paper_lbfgs)
  add_test(NAME regression.${minimizer}
           COMMAND bash -c "rm -rf regression_${minimizer} && $<TARGET_FILE:gelnet> run ${PROJECT_SOURCE_DIR}/config/regression.yaml --set relax.minimizer=${minimizer} --out regression_${minimizer} -q > regression_${minimizer}.log && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/compare_tables.py ${PROJECT_SOURCE_DIR}/data/regression/${minimizer} regression_${minimizer} --rtol 1e-9 --atol 1e-9"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(regression.${minimizer} PROPERTIES LABELS "regression" TIMEOUT 300)
endforeach()

# Against the paper (label "paper"): Table I at 64 x 48 with the paper's
# ensemble (10 realisations, 13 at 49.5%) and protocol (paper_lbfgs), about
# 2 minutes, compared cell by cell with the paper's Table I
# (data/paper/table1.csv) at |z| <= 3.3 with sigma from the jackknife spread
# of the realisations (0.1% false alarms per cell; scripts/check_table1.py
# states how), and the paper's qualitative findings. The cells that disagree
# must be exactly data/paper/known_differences.csv, each explained in
# docs/reproduction.md: a new disagreement fails, and so does a listed one
# that agrees again.
add_test(NAME paper.table1
         COMMAND bash -c "rm -rf paper_table1_ci && $<TARGET_FILE:gelnet> run ${PROJECT_SOURCE_DIR}/config/paper/table1_ci.yaml --out paper_table1_ci -q > paper_table1_ci.log && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_table1.py paper_table1_ci --report paper_table1_ci/check.csv"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(paper.table1 PROPERTIES LABELS "paper" TIMEOUT 1800)

# Table I at the paper's size (1024 x 768, the paper's protocol): the stored
# study data/reproduction/paper/table1 against the paper the same way, with its
# own known differences (data/paper/known_differences_paper_size.csv, each
# explained in docs/reproduction.md). While the production runs, the
# concentrations with fewer than 5 stored realisations are listed as unchecked:
# a jackknife error over 2 or 3 networks is too uncertain to judge a cell by
# (2 networks at c = 0.2 gave 0.0001 for H_1, where 10 give about 0.003).
add_test(NAME paper.table1_paper_size
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_table1.py
                 ${PROJECT_SOURCE_DIR}/data/reproduction/paper/table1
                 --min-realizations 5 --allow-none-checked
                 --known ${PROJECT_SOURCE_DIR}/data/paper/known_differences_paper_size.csv
                 --report paper_table1_paper_size_check.csv
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(paper.table1_paper_size PROPERTIES LABELS "paper" TIMEOUT 120)

# compare_tables.py itself: identical and sub-tolerance copies of the stored
# tables pass; a changed cell, a NaN, a missing column or row fail.
add_test(NAME regression.compare_tables_self_test
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/compare_tables.py
                 --self-test ${PROJECT_SOURCE_DIR}/data/regression/lbfgs --rtol 1e-9 --atol 1e-9)
set_tests_properties(regression.compare_tables_self_test PROPERTIES LABELS "regression" TIMEOUT 60)
target_compile_definitions(config_test PRIVATE GELNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(io_test PRIVATE GELNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The key table of docs/options.md is generated: it must equal `gelnet
# options --markdown` (the diff is printed; scripts/update_options_table.sh
# --write regenerates it).
add_test(NAME docs.options_table
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/update_options_table.sh
                 $<TARGET_FILE:gelnet> ${PROJECT_SOURCE_DIR}/docs/options.md)
set_tests_properties(docs.options_table PROPERTIES LABELS "docs" TIMEOUT 60)

# scripts/figures.py: the numbers it plots for hand-made inputs, the PNG files
# it writes for a hand-made reproduction directory, skipped figures and the
# malformed-file error. Needs no built target.
add_test(NAME scripts.figures
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/figures_test.py -v)
set_tests_properties(scripts.figures PROPERTIES LABELS "scripts" TIMEOUT 300)

# scripts/check_table1.py (the test against the paper): z of a cell, new and
# stale known differences, contradicted and unresolved trends, bad input.
add_test(NAME scripts.check_table1
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_table1_test.py -v)
set_tests_properties(scripts.check_table1 PROPERTIES LABELS "scripts" TIMEOUT 120)

# The README's "Two commands" as written (label "readme"): read from
# README.md with markdown-it, the first command's part after scripts/setup.sh
# runs in a fresh directory and must write the figures the README names; the
# second must be what .ci/run runs. About half a minute.
add_test(NAME readme.two_commands
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_test.py
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(readme.two_commands PROPERTIES LABELS "readme" TIMEOUT 900)

# The Python package gelnet (src/python/, docs/python.md), label "python":
# pytest (Debian's python3-pytest) on tests/python/, one test per file, with
# the package from this build tree and the CLI beside it for the bit-for-bit
# comparisons (the same networks, displacements, summaries, analysis files,
# tables and run directories from both), every error path, Ctrl-C, the GIL,
# and docs/python.md's example run as written (python.docs). About a minute.
if(GELNET_BUILD_PYTHON)
  foreach(part network relax options analysis files experiment docs)
    add_test(NAME python.${part}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${part}.py
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python.${part} PROPERTIES LABELS "python" TIMEOUT 600
      ENVIRONMENT "GELNET_PYTHONPATH=${PROJECT_BINARY_DIR}/python;GELNET_BINARY=$<TARGET_FILE:gelnet>;GELNET_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
  endforeach()
endif()
