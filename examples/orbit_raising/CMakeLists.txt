add_executable(orbit_raising main.cc settings.cc)
target_link_libraries(orbit_raising PRIVATE libopt_driver libopt::orbit_raising libopt::collocation libopt::shooting libopt::direct)
