#pragma once
// Files and directories a driver run must not leave behind when SIGINT,
// SIGTERM, SIGHUP or SIGQUIT ends it: its temporaries, its lock file, the
// output directories it created. The handler only unlinks and rmdirs
// (async-signal-safe), then lets the signal end the process as before.
// A signal the process ignores (e.g. SIGHUP under nohup) stays ignored, and
// a handler the program installed itself is left in place.

#include <string>

#include <signal.h>

namespace driver::signal_cleanup {

// Removes `path` on a fatal signal (rmdir if `directory`; it only goes if
// empty). Returns a slot for release(), or -1 when every slot is taken
// (the next run's clean-up of stale temporaries covers those).
int add(const std::string& path, bool directory = false);
// `path` of `slot` is no longer removed (renamed into place, or removed).
void release(int slot);

// Holds the signals back while it lives, so a group of renames is not cut
// in two; a signal that came meanwhile is delivered at its end.
class Block {
 public:
  Block();
  ~Block();
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace driver::signal_cleanup
