file(GLOB LIBOPT_CORE_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc")
libopt_add_test(libopt_core_tests SOURCES ${LIBOPT_CORE_TESTS} LIBS libopt::core)
