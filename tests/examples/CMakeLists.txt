file(GLOB DRIVER_SUPPORT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/driver_*_test.cc")
libopt_add_test(driver_support_tests SOURCES ${DRIVER_SUPPORT_TESTS} LIBS libopt_driver)
