#pragma once
// The output directory of one driver run. A driver opens it after reading
// its settings and before solving, so an unusable --output is a usage error
// (exit 2) found before any work, and two runs into one directory cannot mix:
//
//   - the directory (and missing parents) is created, and must be writable;
//   - an exclusive flock on DIR/.libopt-lock: a second run is refused;
//   - temporaries an interrupted run left (DIR/.libopt-tmp.*) are removed;
//   - DIR/.libopt-manifest lists the files the last run wrote. The next run
//     removes those (and only those) it does not write again, so the
//     directory always holds one run's results and never loses a file the
//     user put there (see OutputFiles::commit).

#include <cstddef>
#include <string>
#include <vector>

namespace driver {

inline constexpr const char* kManifestName = ".libopt-manifest";
inline constexpr const char* kLockName = ".libopt-lock";
inline constexpr const char* kTempPrefix = ".libopt-tmp.";  // + pid + "." + file name

// Result file names are plain names in the directory: no '/', not "." or
// "..", not starting with ".libopt-" (ours), at most this long (so the
// temporary name stays within the file system's 255 bytes).
constexpr std::size_t kMaxOutputNameLength = 200;
// Empty if `name` may be a result file name, else why not.
std::string check_output_name(const std::string& name);

class OutputDirectory {
 public:
  // Throws ConfigError (exit 2) saying why, with the system's reason, when
  // `path` cannot be created or written, is not a directory, or another run
  // holds it.
  explicit OutputDirectory(std::string path);
  // Releases the lock and removes the lock file; when nothing was committed,
  // also the directories the constructor created (if still empty).
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

  // The names the previous run's manifest lists (valid result names only:
  // a damaged manifest cannot make a run delete anything else).
  std::vector<std::string> previous_files() const;
  // Writes the manifest (through a temporary and a rename).
  void record(const std::vector<std::string>& files) const;
  // Results are in place: keep the directories on destruction.
  void set_committed() { committed_ = true; }

 private:
  void release();
  void create();
  void lock();
  void probe_writable() const;
  void remove_stale_temporaries() const;

  std::string path_;
  std::vector<std::string> created_;   // outermost first
  std::vector<int> created_slots_;     // signal_cleanup slots of created_
  int lock_fd_ = -1;
  int lock_slot_ = -1;
  bool committed_ = false;
};

}  // namespace driver
