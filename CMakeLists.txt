cmake_minimum_required(VERSION 3.22)
project(sloshwing VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Strongly coupled fuel slosh, structure and aerodynamics of a wing section")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SLOSHWING_BUILD_TESTS "Build the tests" ON)
option(SLOSHWING_BUILD_BENCHMARKS "Build the benchmarks" ON)
# The flow and fuel solvers are built for the instruction set of the machine that builds them
# (AVX-512, AVX2, FMA, ...), as simulation codes usually are; see core/cmake/SloshwingArch.cmake.
option(SLOSHWING_NATIVE_ARCH "Compile the solvers for the building machine's CPU (-march=native)" ON)
# Sanitizers for everything built here, the plugins too (they are loaded into the sanitized
# executable at run time): e.g. "address,undefined" (the `asan` preset, `make sanitize`).
set(SLOSHWING_SANITIZE "" CACHE STRING "Sanitizers to build with, as for -fsanitize= (empty: none)")
if(SLOSHWING_SANITIZE)
  add_compile_options(-fsanitize=${SLOSHWING_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SLOSHWING_SANITIZE})
endif()

# Executables in bin/ and plugins in plugins/ of the build tree: the loader looks for plugins in
# ../plugins next to the executable, so a build runs without installing.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(SLOSHWING_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
# The one Python that the viz/ scripts, --plot and the tests that run scripts use: Debian's, which
# has the python3-h5py, -numpy and -matplotlib packages (the python3 first on PATH may not). At run
# time the environment variable SLOSHWING_PYTHON overrides it.
set(SLOSHWING_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with h5py, numpy and matplotlib for viz/ and the tests")

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/core/cmake)
include(SloshwingWarnings)
include(SloshwingArch)
include(SloshwingDependencies)
include(SloshwingPlugin)

# Testing is enabled before the plugins are added: plugins/CMakeLists.txt adds their contract
# tests (sloshwing_add_plugin_test), and CTest sees no test of a directory added before
# enable_testing().
if(SLOSHWING_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(core)
add_subdirectory(plugins)
if(SLOSHWING_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SLOSHWING_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
