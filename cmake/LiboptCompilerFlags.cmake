# Warnings for every target of the project, sanitizers for the test build.
add_compile_options(-Wall -Wextra)
if(LIBOPT_WERROR)
  # Every third-party library reaches the compiler through an imported
  # target, whose include directories CMake passes as -isystem: their
  # headers' warnings are suppressed and cannot fail the build. Keep it so
  # (link imported targets; never add /usr/include/... as a plain include).
  add_compile_options(-Werror)
endif()
if(LIBOPT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LIBOPT_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC's -Wmaybe-uninitialized gives false positives under ASan (inside
  # libstdc++'s <regex>, <functional>); the sanitizer itself checks this.
  add_compile_options(-Wno-maybe-uninitialized)
endif()
