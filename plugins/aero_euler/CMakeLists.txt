# The solver is a static library so that the unit tests (tests/unit/euler_*_test.cpp) link the code
# the plugin runs; the plugin module adds only the SDK glue.
add_library(sloshwing_aero_euler_solver STATIC
  o_grid.cpp
  grid_cache.cpp
  grid_metrics.cpp
  jst_scheme.cpp
  residual_smoothing.cpp
  pseudo_time_solver.cpp
  grid_transfer.cpp
  multigrid.cpp
  dual_time.cpp
  surface_loads.cpp
  section_flow.cpp
  flow_output.cpp)
target_link_libraries(sloshwing_aero_euler_solver PUBLIC sloshwing::sdk OpenMP::OpenMP_CXX)
target_compile_features(sloshwing_aero_euler_solver PUBLIC cxx_std_20)
set_target_properties(sloshwing_aero_euler_solver PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
sloshwing_warnings(sloshwing_aero_euler_solver)

sloshwing_add_plugin(aero_euler SOURCES aero_euler.cpp LINK sloshwing_aero_euler_solver OpenMP::OpenMP_CXX)
sloshwing_warnings(sloshwing_aero_euler)
sloshwing_native_arch(sloshwing_aero_euler_solver sloshwing_aero_euler)
