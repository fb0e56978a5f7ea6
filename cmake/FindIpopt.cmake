# FindIpopt
# ---------
# Debian 12's Ipopt 3.11 ships only ipopt.pc, no CMake package. This module
# asks pkg-config and creates the imported target
#   Ipopt::Ipopt
# (its include directories are SYSTEM for consumers, as for every imported
# target). Installed with the libopt package, which finds it for
# libopt::direct.
include(FindPackageHandleStandardArgs)
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(PC_IPOPT QUIET IMPORTED_TARGET ipopt)
endif()
find_package_handle_standard_args(Ipopt
  REQUIRED_VARS PC_IPOPT_LINK_LIBRARIES
  VERSION_VAR PC_IPOPT_VERSION
  REASON_FAILURE_MESSAGE "needs pkg-config and ipopt.pc (Debian: coinor-libipopt-dev)")
if(Ipopt_FOUND AND NOT TARGET Ipopt::Ipopt)
  add_library(Ipopt::Ipopt INTERFACE IMPORTED)
  set_target_properties(Ipopt::Ipopt PROPERTIES INTERFACE_LINK_LIBRARIES PkgConfig::PC_IPOPT)
endif()
