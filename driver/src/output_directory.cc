#include "driver/output_directory.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "driver/config.h"
#include "driver/signal_cleanup.h"

namespace driver {
namespace {

std::string reason() { return std::strerror(errno); }

std::string parent_of(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

std::string check_output_name(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name.size() > kMaxOutputNameLength) {
    return "is " + std::to_string(name.size()) + " characters long (at most " +
           std::to_string(kMaxOutputNameLength) + ")";
  }
  if (name == "." || name == "..") return "is not a file name";
  if (name.find('/') != std::string::npos || name.find('\0') != std::string::npos) {
    return "must not contain '/' or NUL";
  }
  if (starts_with(name, ".libopt-")) return "starts with '.libopt-', reserved for the run's own files";
  return "";
}

OutputDirectory::OutputDirectory(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw ConfigError("--output is empty; name a directory");
  while (path_.size() > 1 && path_.back() == '/') path_.pop_back();
  try {
    create();
    lock();
    probe_writable();
    remove_stale_temporaries();
  } catch (...) {
    release();
    throw;
  }
}

OutputDirectory::~OutputDirectory() { release(); }

void OutputDirectory::release() {
  if (lock_fd_ >= 0) {
    // Unlinked while still locked: a run that opened the old file then
    // finds its inode gone from the directory and tries again (see lock()).
    ::unlink(file(kLockName).c_str());
    ::close(lock_fd_);
    lock_fd_ = -1;
  }
  signal_cleanup::release(lock_slot_);
  lock_slot_ = -1;
  for (std::size_t i = created_.size(); i-- > 0;) {
    if (!committed_) ::rmdir(created_[i].c_str());  // only if still empty
    signal_cleanup::release(created_slots_[i]);
  }
  created_.clear();
  created_slots_.clear();
}

void OutputDirectory::create() {
  struct stat st;
  if (::stat(path_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) {
      throw ConfigError("output '" + path_ + "' exists and is not a directory; choose another --output");
    }
    return;
  }
  if (errno != ENOENT) throw ConfigError("cannot use output directory '" + path_ + "': " + reason());
  // Missing parents first, outermost first.
  std::vector<std::string> missing = {path_};
  for (std::string p = parent_of(path_); p != "." && p != "/" && p != path_; p = parent_of(p)) {
    if (::stat(p.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) {
        throw ConfigError("cannot create output directory '" + path_ + "': '" + p +
                          "' is not a directory");
      }
      break;
    }
    missing.push_back(p);
  }
  for (std::size_t i = missing.size(); i-- > 0;) {
    if (::mkdir(missing[i].c_str(), 0777) != 0 && errno != EEXIST) {
      throw ConfigError("cannot create output directory '" + missing[i] + "': " + reason());
    }
    created_.push_back(missing[i]);
    created_slots_.push_back(signal_cleanup::add(missing[i], true));
  }
}

void OutputDirectory::lock() {
  const std::string lock_path = file(kLockName);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw ConfigError("cannot write into output directory '" + path_ + "': " + reason());
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd);
      if (err == EWOULDBLOCK) {
        throw ConfigError("output directory '" + path_ + "' is in use by another run (it holds " +
                          lock_path + "); wait for it to finish or choose another --output");
      }
      errno = err;
      throw ConfigError("cannot lock output directory '" + path_ + "': " + reason());
    }
    // The holder before us may have unlinked the file we opened: lock the one in the directory.
    struct stat held, now;
    if (::fstat(fd, &held) == 0 && ::stat(lock_path.c_str(), &now) == 0 && held.st_ino == now.st_ino &&
        held.st_dev == now.st_dev) {
      lock_fd_ = fd;
      lock_slot_ = signal_cleanup::add(lock_path);
      return;
    }
    ::close(fd);
  }
  throw ConfigError("cannot lock output directory '" + path_ + "': its lock file keeps changing");
}

// The lock file may be a stale one that could be opened although the
// directory no longer takes new files (read-only mount, full disk).
void OutputDirectory::probe_writable() const {
  const std::string probe = file(std::string(kTempPrefix) + std::to_string(::getpid()) + ".probe");
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw ConfigError("cannot write into output directory '" + path_ + "': " + reason());
  ::close(fd);
  ::unlink(probe.c_str());
}

// We hold the lock, so every temporary of ours in the directory is from a
// run that was killed before it could remove it.
void OutputDirectory::remove_stale_temporaries() const {
  DIR* dir = ::opendir(path_.c_str());
  if (!dir) throw ConfigError("cannot read output directory '" + path_ + "': " + reason());
  std::vector<std::string> stale;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (starts_with(name, kTempPrefix)) stale.push_back(name);
  }
  ::closedir(dir);
  for (const std::string& name : stale) {
    struct stat st;
    if (::lstat(file(name).c_str(), &st) == 0 && !S_ISDIR(st.st_mode)) ::unlink(file(name).c_str());
  }
}

std::vector<std::string> OutputDirectory::previous_files() const {
  std::vector<std::string> names;
  std::ifstream in(file(kManifestName));
  std::set<std::string> seen;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (!check_output_name(line).empty() || !seen.insert(line).second) continue;
    names.push_back(line);
  }
  return names;
}

void OutputDirectory::record(const std::vector<std::string>& files) const {
  std::ostringstream s;
  s << "# Files the last libopt driver run wrote into this directory, one a line.\n"
       "# The next run into it removes those it does not write again.\n";
  for (const std::string& name : files) s << name << "\n";
  const std::string target = file(kManifestName);
  const std::string tmp = file(std::string(kTempPrefix) + std::to_string(::getpid()) + "." + kManifestName);
  const int slot = signal_cleanup::add(tmp);
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  out << s.str();
  out.close();
  if (!out || ::rename(tmp.c_str(), target.c_str()) != 0) {
    const std::string why = reason();
    ::unlink(tmp.c_str());
    signal_cleanup::release(slot);
    throw std::runtime_error("cannot write '" + target + "': " + why);
  }
  signal_cleanup::release(slot);
}

}  // namespace driver
