# Benchmarks: they print figures (throughput, speed-ups, costs) and assert nothing; `make bench`
# builds and runs them. Performance goals live here, never in the timed tests.
find_package(benchmark REQUIRED)
add_custom_target(benchmarks)
foreach(bench euler_bench sph_bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${bench}.cpp)
    add_executable(${bench} EXCLUDE_FROM_ALL ${bench}.cpp)
    target_include_directories(${bench} PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
    target_link_libraries(${bench} PRIVATE benchmark::benchmark sloshwing::sdk OpenMP::OpenMP_CXX)
    add_dependencies(benchmarks ${bench})
  endif()
endforeach()
# Compiled as the solvers are (the SPH pair sums are header code, compiled in sph_bench itself).
sloshwing_native_arch(euler_bench sph_bench)
target_link_libraries(euler_bench PRIVATE sloshwing_aero_euler_solver HDF5::HDF5)
# The coupled flutter run goes through the sloshwing command and its plugins.
add_dependencies(euler_bench sloshwing)
target_compile_definitions(euler_bench PRIVATE SLOSHWING_EXECUTABLE="$<TARGET_FILE:sloshwing>"
                                               SLOSHWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
