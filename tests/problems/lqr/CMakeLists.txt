libopt_add_test(lqr_problem_tests
  SOURCES rendezvous_test.cc response_metrics_test.cc vlm_table_test.cc pitch_design_test.cc
          pitch_simulation_test.cc
  LIBS libopt::lqr)
# The source documents are not part of the repository; point this at the
# folder of their plain-text copies (or set $LIBOPT_SEED_DIR when running) to
# compare every shipped VLM table value with the thesis' printed Appendix A.
set(LIBOPT_SEED_DIR "" CACHE PATH
    "Folder with the source documents' plain text (vlm-onboard-computer-thesis.txt, ...); optional")
target_compile_definitions(lqr_problem_tests PRIVATE LIBOPT_SEED_DIR="${LIBOPT_SEED_DIR}")
