# sloshwing_native_arch(<target>...): compiles the targets for the CPU of the building machine
# (-march=native) when SLOSHWING_NATIVE_ARCH is on. Given to the solvers' hot loops (the Euler
# scheme, the SPH pair sums) and the benchmarks that time them, not to the rest: on the 2-core
# AMD EPYC development machine the Euler pseudo-iteration takes 0.22 us per cell with it and 0.25
# without (x86-64 baseline), and GCC 12 warns falsely about uninitialised AVX-512 values in Eigen
# code compiled this way (GCC bug 105593), which the solvers do not use.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native SLOSHWING_COMPILER_HAS_MARCH_NATIVE)

function(sloshwing_native_arch)
  if(SLOSHWING_NATIVE_ARCH AND SLOSHWING_COMPILER_HAS_MARCH_NATIVE)
    foreach(target ${ARGN})
      target_compile_options(${target} PRIVATE -march=native)
    endforeach()
  endif()
endfunction()
