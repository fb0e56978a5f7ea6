# libopt::parallel — the std::thread pool (TaskPool) of the back-ends that
# evaluate in parallel: shooting's segments, the direct transcription's points,
# collocation's points and Newton's condensed blocks.
libopt_add_module(parallel
  SOURCES src/task_pool.cc
  PUBLIC_LIBS Threads::Threads)
