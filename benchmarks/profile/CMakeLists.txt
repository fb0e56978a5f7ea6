# direct_profile: repeats one direct solve (orbit transfer or VLS thesis) so
# that a sampling profiler (perf record) sees only that path. See
# benchmarks/README.md.
add_executable(direct_profile direct_profile.cc)
target_link_libraries(direct_profile PRIVATE libopt::solve libopt::vls libopt::orbit_raising libopt::direct)

# collocation_profile: the same for the collocation solves from their cold
# starts (orbit transfer, VLS thesis).
add_executable(collocation_profile collocation_profile.cc)
target_link_libraries(collocation_profile PRIVATE libopt::solve libopt::vls libopt::orbit_raising libopt::collocation)
