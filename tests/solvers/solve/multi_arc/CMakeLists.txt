# The multi-arc formulation (libopt/multi_arc.h) on bang–bang and
# bang–singular–bang problems with closed-form or cross-checked answers.
file(GLOB MULTI_ARC_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc")
libopt_add_test(multi_arc_tests SOURCES ${MULTI_ARC_TESTS} LIBS libopt::solve libopt::sounding_rocket)
