# libopt::direct — direct transcription of the multi-phase OCP (separated
# Hermite–Simpson) solved by Ipopt. Ipopt stays a private dependency: no
# Ipopt header appears in include/.
libopt_add_module(direct
  SOURCES src/direct.cc src/transcription.cc src/ipopt_adapter.cc
  PRIVATE_LIBS libopt::parallel Ipopt::Ipopt)
