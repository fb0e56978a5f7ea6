# libopt::simulation — generic ODE integration through SUNDIALS CVODES
# (Adams or BDF, dense Newton), for closed-loop responses and re-simulation
# of optimal trajectories. SUNDIALS headers stay private to this module.
libopt_add_module(simulation
  SOURCES src/ode_integrator.cc
  PRIVATE_LIBS SUNDIALS::cvodes_shared)
