sloshwing_add_plugin(fuel_sph SOURCES fuel_sph.cpp configuration.cpp LINK OpenMP::OpenMP_CXX)
sloshwing_warnings(sloshwing_fuel_sph)
sloshwing_native_arch(sloshwing_fuel_sph)
