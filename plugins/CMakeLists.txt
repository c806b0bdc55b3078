# Each plugin depends on the SDK (core/include) only, never on another plugin.
# Installed beside the executable, where the loader looks: <prefix>/lib/sloshwing/plugins.
set(SLOSHWING_INSTALL_PLUGINS_TO ${SLOSHWING_PLUGIN_INSTALL_DIR})
add_subdirectory(structure_pitch_plunge)
add_subdirectory(structure_prescribed)
add_subdirectory(aero_linear)
add_subdirectory(fuel_frozen)
add_subdirectory(fuel_pendulum)
add_subdirectory(fuel_sph)
add_subdirectory(aero_euler)
add_subdirectory(structure_hinged_box)

# Every plugin's contract test (`sloshwing contract`, labelled "integration" like the other tests
# that run the command): a small shipped case that uses the plugin, cut to seconds with --set
# overrides as the integration tests cut them. Some scenes carry two plugins; each plugin's test is
# named after it.
if(SLOSHWING_BUILD_TESTS)
  set(cases ${PROJECT_SOURCE_DIR}/cases)
  # 64 x 32 cells, as tests/integration/euler_run_test.cpp runs the Euler cases. A retrial starts
  # from the committed flow: with retrial_start = "last_trial" (the default) a repeated trial starts
  # from where the last one ended and differs from it within the inner tolerance, by design.
  set(coarse_euler aerodynamics.cells_around=64 aerodynamics.cells_normal=32 aerodynamics.wall_spacing_chords=0.006
      aerodynamics.far_field_radius_chords=20 [[aerodynamics.retrial_start="committed"]])
  # Structure alone: Isogai's section in free vibration.
  sloshwing_add_plugin_test(pitch_plunge CASE ${cases}/isogai_free_vibration.toml)
  # Isogai's section with thin-aerofoil aerodynamics.
  sloshwing_add_plugin_test(aero_linear CASE ${cases}/isogai_linear_flutter.toml)
  # Isogai's section in transonic flow, 4 steps per run on the coarse grid.
  sloshwing_add_plugin_test(aero_euler CASE ${cases}/isogai_flutter.toml STEPS 4 SET ${coarse_euler})
  # The hinged sloshing box with SPH fuel, 3 rows of particles (slosh_scenes_test.cpp's coarse box).
  sloshwing_add_plugin_test(fuel_sph CASE ${cases}/slosh_box.toml SET fuel.fuel_sph.dx=0.0124)
  # The same box with the fuel frozen: the box's stick-slip bearing under a coupled load.
  sloshwing_add_plugin_test(hinged_box CASE ${cases}/slosh_box.toml SET [[fuel.plugin="fuel_frozen"]])
  # A tank swayed harmonically: SPH fuel at 6 rows under prescribed motion, and frozen fuel.
  sloshwing_add_plugin_test(prescribed CASE ${cases}/forced_sway.toml SET fuel.fuel_sph.dx=0.025)
  sloshwing_add_plugin_test(fuel_frozen CASE ${cases}/forced_sway.toml SET [[fuel.plugin="fuel_frozen"]])
  # The equivalent pendulums of a swayed rectangular tank.
  sloshwing_add_plugin_test(fuel_pendulum CASE ${cases}/pendulum_sway.toml)
  foreach(p pitch_plunge aero_linear aero_euler fuel_sph hinged_box prescribed fuel_frozen fuel_pendulum)
    set_tests_properties(contract_${p} PROPERTIES LABELS integration)
  endforeach()
endif()
