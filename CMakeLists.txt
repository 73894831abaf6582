# 3.22 is what the build really uses (Debian 12 ships 3.25):
#   3.22  gtest_discover_tests(... TEST_FILTER) in tests/ (older CMake ignores
#         the keyword and registers every test twice, unit and statistical);
#   3.20  FindGTest's GTest::gtest / GTest::gtest_main targets (tests/), and
#         `ctest --test-dir` in scripts/test.sh;
#   3.18  find_path/find_library(... REQUIRED) in src/relax/.
cmake_minimum_required(VERSION 3.22)
project(gelnet VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the relaxation is the hot path and Debug is ~10x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_compile_options(-Wall -Wextra -Wpedantic)

# Sanitizer builds (scripts/test.sh builds build-asan and build-tsan):
#   -DGELNET_SANITIZE=address,undefined   ASan + UBSan, any report is fatal
#   -DGELNET_SANITIZE=thread              TSan
# Applied to every target, compile and link. Only gelnet's own code is
# instrumented: Ceres, glog, CHOLMOD, BLAS, yaml-cpp and HDF5 are Debian's.
set(GELNET_SANITIZE "" CACHE STRING
    "Sanitizers: empty (none), address,undefined or thread")
set_property(CACHE GELNET_SANITIZE PROPERTY STRINGS "" "address,undefined" "thread")
if(GELNET_SANITIZE STREQUAL "address,undefined")
  set(GELNET_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=all)
elseif(GELNET_SANITIZE STREQUAL "thread")
  set(GELNET_SANITIZE_FLAGS -fsanitize=thread -fno-omit-frame-pointer)
elseif(NOT GELNET_SANITIZE STREQUAL "")
  message(FATAL_ERROR "GELNET_SANITIZE is '${GELNET_SANITIZE}': "
                      "expected empty, 'address,undefined' or 'thread'")
endif()
if(GELNET_SANITIZE_FLAGS)
  message(STATUS "Sanitizers: ${GELNET_SANITIZE} (GELNET_SANITIZE)")
  add_compile_options(${GELNET_SANITIZE_FLAGS})
  add_link_options(${GELNET_SANITIZE_FLAGS})
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.0 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS CXX)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)

# Gwyddion's libraries (.gwy files and its tip morphology, seen only by
# src/io/gwyddion.cc), found directly: gwyddion.pc would pull in GTK.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GELNET_GLIB glib-2.0 gobject-2.0)
if(NOT GELNET_GLIB_FOUND)
  message(FATAL_ERROR "GLib and GObject (glib-2.0, gobject-2.0) not found: "
                      "install the Debian package libglib2.0-dev")
endif()
find_path(GWYDDION_INCLUDE_DIR libprocess/gwyprocess.h PATH_SUFFIXES gwyddion)
find_path(GWYDDION_CONFIG_INCLUDE_DIR gwyconfig.h
          PATH_SUFFIXES gwyddion lib/gwyddion/include)
find_library(GWYPROCESS_LIBRARY gwyprocess2)
find_library(GWYDDION_LIBRARY gwyddion2)
if(NOT GWYDDION_INCLUDE_DIR OR NOT GWYDDION_CONFIG_INCLUDE_DIR
   OR NOT GWYPROCESS_LIBRARY OR NOT GWYDDION_LIBRARY)
  message(FATAL_ERROR "Gwyddion's libraries not found (headers "
                      "gwyddion/libprocess/gwyprocess.h and gwyconfig.h, "
                      "libgwyprocess2, libgwyddion2): install the Debian "
                      "package libgwyddion20-dev")
endif()

# The Python package gelnet (src/python/, docs/python.md), a layer beside the
# CLI over the same libraries: built by default when Debian's pybind11-dev and
# the headers of Python 3 (python3-dev) are found, for the interpreter
# Python3_EXECUTABLE, by default /usr/bin/python3 (Debian's, which sees
# Debian's NumPy; an interpreter first on PATH may not). -DGELNET_PYTHON=OFF
# leaves it out. The extension is a shared object that links the static
# libraries below, so they are compiled as position-independent code when it
# is built (Debian's compiler makes position-independent executables anyway;
# the CLI's results are the same bit for bit, docs/python.md says how that was
# checked).
option(GELNET_PYTHON "Build the Python package gelnet (needs pybind11-dev)" ON)
set(GELNET_BUILD_PYTHON OFF)
if(GELNET_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
        "The Python the package gelnet is built for (Debian's by default)")
  endif()
  find_package(Python3 3.7 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(GELNET_BUILD_PYTHON ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    message(STATUS "Python package gelnet: pybind11 ${pybind11_VERSION}, "
                   "${Python3_EXECUTABLE} (${Python3_VERSION})")
  else()
    message(STATUS "Python package gelnet not built: needs pybind11-dev and "
                   "python3-dev (bash scripts/setup.sh installs them)")
  endif()
endif()

# Libraries in dependency order, each linking only those before it:
#   util -> network -> relax -> analysis -> io -> experiment -> cli
# (io: the file formats; experiment: the configuration and the orchestration).
# Only gelnet_relax sees Ceres; HDF5 and Gwyddion only gelnet_io; yaml-cpp
# the configuration (experiment/config.cc) and io's summary.yaml reader.
add_subdirectory(src/util)
add_subdirectory(src/network)
add_subdirectory(src/relax)
add_subdirectory(src/analysis)
add_subdirectory(src/io)
add_subdirectory(src/experiment)
add_subdirectory(src/cli)
if(GELNET_BUILD_PYTHON)
  add_subdirectory(src/python)
endif()
add_subdirectory(benchmarks)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
