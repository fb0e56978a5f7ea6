# orbit_raising — the Bryson & Ho maximum-radius transfer driver.
libopt_require("driver orbit_raising" libopt::solve)
libopt_add_driver(orbit_raising SOURCES main.cc settings.cc
  LIBS libopt_driver libopt::orbit_raising libopt::solve)
