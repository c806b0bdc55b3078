# Tests: unit/ (one component each), integration/ (the sloshwing command and plugins together,
# each paired with the case it runs), validation/ (against published or analytic values; labelled
# "validation", and "slow" where a run takes minutes; `ctest -L validation` runs them alone).
find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(plugins)

add_library(sloshwing_test_support STATIC support/test_support.cpp)
target_include_directories(sloshwing_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(sloshwing_test_support PUBLIC sloshwing_core GTest::gtest HDF5::HDF5)
target_compile_definitions(sloshwing_test_support PUBLIC
  SLOSHWING_EXE="$<TARGET_FILE:sloshwing>"
  SLOSHWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SLOSHWING_PYTHON="${SLOSHWING_PYTHON}"
  SLOSHWING_BINARY_DIR="${PROJECT_BINARY_DIR}"
  SLOSHWING_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/test-plugins")

function(sloshwing_test_suite name label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*_test.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE sloshwing_test_support GTest::gtest_main ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
  sloshwing_warnings(${name})
  add_dependencies(${name} sloshwing)
  # Tests whose name ends in "Slow" (runs of minutes) are labelled "<label>-slow": `make test`
  # leaves them out, `make validation` and `ctest -L slow` run them.
  # ctest -j2 runs two tests at once, each with two OpenMP threads on a 2-core machine: threads
  # that spin while they wait (libgomp's default) then take the cores from the threads that work,
  # and runs took several times as long. Passive waiting gives the cores back.
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT OMP_WAIT_POLICY=PASSIVE DISCOVERY_TIMEOUT 60
                       TEST_FILTER "-*Slow" WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label}-slow TIMEOUT 3600 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE
                       DISCOVERY_TIMEOUT 60 TEST_FILTER "*Slow" WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

sloshwing_test_suite(unit_tests unit VTK::CommonCore VTK::CommonDataModel VTK::IOXML OpenMP::OpenMP_CXX
                     sloshwing_aero_euler_solver)
sloshwing_test_suite(integration_tests integration)
sloshwing_test_suite(validation_tests validation)
# The integration and validation tests load these plugins at run time.
set(all_plugins sloshwing_pitch_plunge sloshwing_prescribed sloshwing_aero_linear sloshwing_fuel_frozen sloshwing_fuel_pendulum sloshwing_fuel_sph sloshwing_aero_euler sloshwing_hinged_box sloshwing_test_spring_mass sloshwing_test_tuned_mass
    sloshwing_test_probe sloshwing_test_bad_version sloshwing_test_throwing_factory)
add_dependencies(integration_tests ${all_plugins})
add_dependencies(validation_tests ${all_plugins})
