# libopt::nlopt — small smooth constrained parameter optimisation through
# NLopt (SLSQP by default). NLopt stays private: its headers never reach the
# public API, consumers link it transitively.
libopt_add_module(nlopt
  SOURCES
    src/nlopt_options.cc
    src/nlopt_minimize.cc
  PRIVATE_LIBS NLopt::nlopt)
