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
