# The SDK: headers only, the one thing a plugin depends on.
add_library(sloshwing_sdk INTERFACE)
add_library(sloshwing::sdk ALIAS sloshwing_sdk)
target_include_directories(sloshwing_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sloshwing_sdk INTERFACE Eigen3::Eigen)
target_compile_features(sloshwing_sdk INTERFACE cxx_std_20)
set_target_properties(sloshwing_sdk PROPERTIES EXPORT_NAME sdk)

# Two layers. The coupling kernel: case files, plugin loading, the coupling scheduler, outputs and
# the run. It knows no aeroelastic model; everything physical is in the plugins.
add_library(sloshwing_kernel STATIC
  src/case/case_file.cpp
  src/case/run_settings.cpp
  src/plugins/plugin_loader.cpp
  src/plugins/plugin_exceptions.cpp
  src/coupling/acceleration.cpp
  src/coupling/aitken.cpp
  src/coupling/iqn_ils.cpp
  src/coupling/relaxation.cpp
  src/coupling/convergence.cpp
  src/coupling/fuel_between_passes.cpp
  src/coupling/predictor.cpp
  src/coupling/scheduler.cpp
  src/io/hdf5_handle.cpp
  src/io/history_file.cpp
  src/io/restart_file.cpp
  src/io/vtk_series_writer.cpp
  src/run/logging.cpp
  src/run/progress.cpp
  src/run/scene.cpp
  src/run/run.cpp
  src/run/output_lock.cpp
  src/run/version.cpp
  src/run/wait_policy.cpp)
target_include_directories(sloshwing_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sloshwing_kernel
  PUBLIC sloshwing::sdk spdlog::spdlog HDF5::HDF5
  PRIVATE tomlplusplus::tomlplusplus Boost::headers Boost::filesystem ${CMAKE_DL_LIBS}
          VTK::CommonCore VTK::CommonDataModel VTK::IOXML OpenMP::OpenMP_CXX)
target_compile_definitions(sloshwing_kernel PRIVATE SLOSHWING_VERSION="${PROJECT_VERSION}")
sloshwing_warnings(sloshwing_kernel)

# The tools on top of it: p-k flutter, response analysis, sweeps and boundary searches, the plugin
# contract check, and the commands that drive them and their plots.
add_library(sloshwing_tools STATIC
  src/flutter/typical_section.cpp
  src/flutter/aerodynamic_matrix.cpp
  src/flutter/pk_solver.cpp
  src/flutter/flutter_point.cpp
  src/flutter/static_divergence.cpp
  src/flutter/flutter_case_reader.cpp
  src/flutter/flutter_csv.cpp
  src/flutter/flutter_plot.cpp
  src/flutter/flutter_command.cpp
  src/analysis/attractor.cpp
  src/analysis/oscillation_fit.cpp
  src/analysis/response_analysis.cpp
  src/analysis/lyapunov.cpp
  src/analysis/spectral_peaks.cpp
  src/analysis/tank_acceleration.cpp
  src/sweep/sweep_grid.cpp
  src/sweep/child_process.cpp
  src/sweep/sweep_runner.cpp
  src/sweep/sweep_summary.cpp
  src/sweep/sweep_command.cpp
  src/sweep/mpi_world.cpp
  src/sweep/boundary_search.cpp
  src/viz/viz_scripts.cpp
  src/contract/plugin_contract.cpp
  src/contract/value_comparison.cpp
  src/cli/analysis_commands.cpp
  src/cli/plugin_keys_command.cpp)
target_link_libraries(sloshwing_tools PUBLIC sloshwing_kernel PRIVATE Boost::headers Boost::filesystem CLI11::CLI11 OpenMP::OpenMP_CXX)
# The source tree is where `--plot` finds viz/ when run from a build; installs use share/sloshwing/viz.
target_compile_definitions(sloshwing_tools PRIVATE SLOSHWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SLOSHWING_PYTHON="${SLOSHWING_PYTHON}")
# Sweeps share their points out over MPI ranks when MPI is there; without it they run on local
# worker processes only.
if(TARGET MPI::MPI_C)
  target_link_libraries(sloshwing_tools PRIVATE MPI::MPI_C)
  target_compile_definitions(sloshwing_tools PRIVATE SLOSHWING_HAVE_MPI)
endif()
sloshwing_warnings(sloshwing_tools)

# Both layers, for the executable and the tests.
add_library(sloshwing_core INTERFACE)
target_link_libraries(sloshwing_core INTERFACE sloshwing_tools sloshwing_kernel)

add_executable(sloshwing src/cli/main.cpp)
# The name find_package(sloshwing) users see (the installed executable, exported below), here too, so
# that sloshwing_add_plugin_test (SloshwingPlugin.cmake) names the executable one way in and out of tree.
add_executable(sloshwing::sloshwing ALIAS sloshwing)
target_link_libraries(sloshwing PRIVATE sloshwing_core CLI11::CLI11)
# Plugins see the core's exported SDK type information (exceptions, dynamic_cast across the boundary).
set_target_properties(sloshwing PROPERTIES ENABLE_EXPORTS ON
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
sloshwing_warnings(sloshwing)

# Install: the executable, the SDK headers and a CMake package for out-of-tree plugins. The
# executable is in the package as the imported target sloshwing::sloshwing, which an out-of-tree
# plugin's contract test runs (sloshwing_add_plugin_test). It links nothing publicly, so importing
# it pulls in none of the core's dependencies.
set(SLOSHWING_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/sloshwing/plugins CACHE INTERNAL "")
install(TARGETS sloshwing EXPORT sloshwingTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS sloshwing_sdk EXPORT sloshwingTargets)
install(DIRECTORY include/sloshwing DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/viz/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sloshwing/viz
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(EXPORT sloshwingTargets NAMESPACE sloshwing:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sloshwing)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/sloshwingConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/sloshwingConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sloshwing PATH_VARS SLOSHWING_PLUGIN_INSTALL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sloshwingConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sloshwingConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/sloshwingConfigVersion.cmake
  cmake/SloshwingPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sloshwing)
