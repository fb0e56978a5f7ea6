# sounding_rocket — maximum apogee (Goddard), bang–singular–bang, solved by
# libopt::solve's multi-arc path.
libopt_require("driver sounding_rocket" libopt::solve)
libopt_add_driver(sounding_rocket SOURCES main.cc settings.cc
  LIBS libopt_driver libopt::sounding_rocket libopt::solve)
