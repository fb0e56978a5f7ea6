# One folder per solver module built (LIBOPT_MODULES); a test that also
# needs another module says so with libopt_require.
foreach(module IN LISTS LIBOPT_MODULES)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
