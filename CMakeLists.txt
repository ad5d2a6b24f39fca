cmake_minimum_required(VERSION 3.25)
# C is enabled as well as CXX: Debian's VTK 9.1 config needs it.
project(IndentLab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(INDENTLAB_WERROR "Treat warnings as errors" OFF)
# The tests need GoogleTest (scripts/install-deps.sh --tests); without it they
# are off by default, so the programs build from the users' packages alone.
find_package(GTest QUIET)
option(INDENTLAB_BUILD_TESTS "Build the tests" ${GTest_FOUND})
option(INDENTLAB_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(INDENTLAB_BUILD_GUI "Build the Qt6/VTK GUI and renderer" ON)
option(INDENTLAB_SANITIZE_ADDRESS "Build with ASan+UBSan" OFF)
option(INDENTLAB_SANITIZE_THREAD "Build with TSan" OFF)

include(cmake/Warnings.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
# Snapshots deflated off the solver thread (solver/src/io/snapshot_codec.cpp):
# libdeflate (Debian's libdeflate-dev), found through its pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMP COMPONENTS CXX)
# The Python module (app/python/, docs/python.md) is built for one interpreter:
# Python_EXECUTABLE, by default the system's /usr/bin/python3 (Debian's, with
# numpy and pandas), with Debian's pybind11 (pybind11-dev).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module indentlab is built for")
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.10 CONFIG)
endif()

# Off by default in the sanitizer builds: an instrumented extension loads only
# into an interpreter started with the sanitizer's runtime preloaded.
if(pybind11_FOUND AND NOT INDENTLAB_SANITIZE_ADDRESS AND NOT INDENTLAB_SANITIZE_THREAD)
  option(INDENTLAB_BUILD_PYTHON "Build the Python module indentlab (app/python/)" ON)
else()
  option(INDENTLAB_BUILD_PYTHON "Build the Python module indentlab (app/python/)" OFF)
endif()
if(INDENTLAB_BUILD_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "INDENTLAB_BUILD_PYTHON needs pybind11 (pybind11-dev) and Python 3 with its "
                      "headers (python3-dev) for Python_EXECUTABLE")
endif()

add_subdirectory(solver)
if(INDENTLAB_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(INDENTLAB_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()

include(cmake/Package.cmake)

if(INDENTLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
