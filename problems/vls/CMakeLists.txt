# VLS minimum-time ascent (and the 4-stage maximum-final-mass variant),
# planar and in 3-D to inclined orbits, stated through libopt only.
libopt_add_module(vls SOURCES src/aerodynamics.cc src/vehicle.cc src/ascent.cc src/guess.cc
  src/ascent3d.cc src/guess3d.cc)
