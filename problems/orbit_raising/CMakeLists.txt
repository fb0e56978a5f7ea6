# Bryson & Ho maximum-radius orbit transfer, stated through libopt only.
libopt_add_module(orbit_raising SOURCES src/orbit_raising.cc)
