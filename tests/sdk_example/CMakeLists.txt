# An out-of-tree sloshwing plugin: everything a plugin project needs. Build it against an
# installed sloshwing with
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<sloshwing prefix> && cmake --build build
# run it with `sloshwing run case.toml --plugin-path build`, and check it against the plugin
# contract with `ctest --test-dir build` (the test contract_pitch_damper: `sloshwing contract`).
cmake_minimum_required(VERSION 3.22)
project(pitch_damper LANGUAGES CXX)

find_package(sloshwing 0.1 REQUIRED)
sloshwing_add_plugin(pitch_damper SOURCES pitch_damper.cpp)

# include(CTest) enables testing unless the project is configured with -DBUILD_TESTING=OFF.
include(CTest)
if(BUILD_TESTING)
  sloshwing_add_plugin_test(pitch_damper CASE case.toml)
endif()
