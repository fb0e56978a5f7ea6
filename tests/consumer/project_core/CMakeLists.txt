cmake_minimum_required(VERSION 3.22)
project(libopt_consumer_core LANGUAGES CXX)
# A consumer of the generic layer and a problem statement only: it must
# need Eigen and nothing else.
option(LIBOPT_EXPECT_ONLY_EIGEN "Fail unless the solver components are refused (the test disables every other package)" OFF)
if(LIBOPT_EXPECT_ONLY_EIGEN)
  # With SuiteSparse unfindable, asking for collocation must fail cleanly,
  # naming the missing package, without finding anything else.
  find_package(libopt QUIET COMPONENTS collocation)
  if(libopt_FOUND)
    message(FATAL_ERROR "find_package(libopt COMPONENTS collocation) succeeded without SuiteSparse")
  endif()
  message(STATUS "libopt COMPONENTS collocation refused as expected: ${libopt_NOT_FOUND_MESSAGE}")
endif()
find_package(libopt REQUIRED COMPONENTS core orbit_raising)
if(LIBOPT_EXPECT_ONLY_EIGEN)
  foreach(t SuiteSparse::KLU SUNDIALS::cvodes_shared Ipopt::Ipopt NLopt::nlopt SLICOT::SLICOT
            LAPACK::LAPACK Threads::Threads nlohmann_json::nlohmann_json)
    if(TARGET ${t})
      message(FATAL_ERROR "${t} was found: COMPONENTS core orbit_raising should need Eigen only")
    endif()
  endforeach()
endif()
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE libopt::orbit_raising libopt::core)
