add_executable(orbit_raising main.cc)
target_link_libraries(orbit_raising PRIVATE libopt_driver libopt::orbit_raising libopt::solve)
