# VLS minimum-time ascent (and the 4-stage maximum-final-mass variant),
# stated through libopt only.
libopt_add_module(vls SOURCES src/aerodynamics.cc src/vehicle.cc src/ascent.cc src/guess.cc)
