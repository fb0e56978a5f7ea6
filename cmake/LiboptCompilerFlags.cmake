# Warnings for every target of the project, sanitizers for the test build.
add_compile_options(-Wall -Wextra)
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
