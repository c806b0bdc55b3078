# sloshwing_add_plugin(<name> SOURCES <files...> [LINK <targets...>])
# Builds plugin <name> as the loadable module libsloshwing_<name>.so against the SDK, with hidden
# symbols so that only the SLOSHWING_PLUGIN exports are visible. The same function serves plugins
# in this tree and plugins built out of tree against an installed SDK (find_package(sloshwing)).
function(sloshwing_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  if(NOT name MATCHES "^[a-z][a-z0-9_]*$")
    message(FATAL_ERROR "sloshwing plugin name '${name}': use lower-case letters, digits and '_'")
  endif()
  set(target sloshwing_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE sloshwing::sdk ${ARG_LINK})
  target_compile_features(${target} PRIVATE cxx_std_20)
  # A plugin built without a build type (CMake's default for a new project) is still optimised:
  # an unoptimised solver is ten times slower and nothing in the run says why.
  target_compile_options(${target} PRIVATE "$<$<CONFIG:>:-O2>")
  set_target_properties(${target} PROPERTIES
    PREFIX "lib" OUTPUT_NAME "sloshwing_${name}" SUFFIX ".so"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(SLOSHWING_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SLOSHWING_PLUGIN_OUTPUT_DIR})
  endif()
  # Set by the directory that adds the plugins to install (this tree's plugins/, not its tests).
  if(SLOSHWING_INSTALL_PLUGINS_TO)
    install(TARGETS ${target} LIBRARY DESTINATION ${SLOSHWING_INSTALL_PLUGINS_TO})
  endif()
endfunction()

# sloshwing_add_plugin_test(<name> CASE <case file> [STEPS <n>] [SET <table.key=value>...])
# Adds the CTest test contract_<name>: `sloshwing contract` on the case, whose scene must use plugin
# <name> (a target made by sloshwing_add_plugin(<name> ...)), with --plugin-path at that plugin's
# build directory so that the plugin just built is the one loaded. The test fails (exit 4) when a
# plugin of the scene breaks the contract of sloshwing/plugin.hpp: a trial repeated from the same
# committed state that differs, a restart that does not continue the run, a result that depends on
# the number of threads. Each SET is passed as `--set table.key=value` (TOML values, strings in
# their quotes); use them to keep the case to a few seconds. STEPS: coupled steps per run
# (default 6). A relative CASE is taken from the calling CMakeLists.txt's directory.
# The command is the installed executable, sloshwing::sloshwing, out of tree (find_package(sloshwing)),
# and this tree's, by the same name, in it. CTest sees the test only in a project that enables
# testing (include(CTest) or enable_testing()) before the call.
function(sloshwing_add_plugin_test name)
  cmake_parse_arguments(ARG "" "CASE;STEPS" "SET" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "sloshwing_add_plugin_test(${name}): unexpected arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_CASE)
    message(FATAL_ERROR "sloshwing_add_plugin_test(${name}): give the case to run: CASE <case file>")
  endif()
  if(NOT TARGET sloshwing_${name})
    message(FATAL_ERROR "sloshwing_add_plugin_test(${name}): no plugin target sloshwing_${name}; "
                        "call sloshwing_add_plugin(${name} ...) first")
  endif()
  if(TARGET sloshwing::sloshwing)
    set(executable sloshwing::sloshwing)
  elseif(TARGET sloshwing)
    set(executable sloshwing)
  else()
    message(FATAL_ERROR "sloshwing_add_plugin_test(${name}): no sloshwing executable target; "
                        "find_package(sloshwing) first")
  endif()
  get_filename_component(case_file "${ARG_CASE}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  # -q: the test's output is the contract's report (one line per plugin and check) and warnings.
  set(arguments contract "${case_file}" -q --plugin-path "$<TARGET_FILE_DIR:sloshwing_${name}>")
  if(DEFINED ARG_STEPS)
    list(APPEND arguments --steps "${ARG_STEPS}")
  endif()
  foreach(setting IN LISTS ARG_SET)
    list(APPEND arguments --set "${setting}")
  endforeach()
  add_test(NAME contract_${name} COMMAND "$<TARGET_FILE:${executable}>" ${arguments}
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  # ctest -j runs tests side by side: OpenMP threads that spin while they wait (libgomp's default)
  # would take the cores from those that work (see tests/CMakeLists.txt).
  set_tests_properties(contract_${name} PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endfunction()
