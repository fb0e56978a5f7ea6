#include "driver/output.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "driver/signal_cleanup.h"

namespace driver {

void CsvTable::add_row(const std::vector<double>& row) {
  if (row.size() != columns_.size()) {
    throw std::invalid_argument("CsvTable: row has " + std::to_string(row.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  }
  rows_.push_back(row);
}

std::string CsvTable::to_string() const {
  std::ostringstream s;
  for (std::size_t j = 0; j < columns_.size(); ++j) s << (j ? "," : "") << columns_[j];
  s << "\n";
  char buffer[64];
  for (const auto& row : rows_) {
    for (std::size_t j = 0; j < row.size(); ++j) {
      std::snprintf(buffer, sizeof buffer, "%.12g", row[j]);
      s << (j ? "," : "") << buffer;
    }
    s << "\n";
  }
  return s.str();
}

OutputFiles::OutputFiles(OutputDirectory& directory)
    : name_(directory.path()), directory_(&directory) {}

OutputFiles::OutputFiles(std::string directory) : name_(std::move(directory)) {}

OutputFiles::~OutputFiles() {
  for (Entry& e : files_) discard(e);
}

OutputDirectory& OutputFiles::open() {
  if (!directory_) {
    owned_ = std::make_unique<OutputDirectory>(name_);
    directory_ = owned_.get();
  }
  return *directory_;
}

void OutputFiles::add(const std::string& name, std::string contents) {
  const std::string why = check_output_name(name);
  if (!why.empty()) throw std::invalid_argument("output file name '" + name + "' " + why);
  for (Entry& e : files_) {
    if (e.name == name) {
      e.contents = std::move(contents);
      e.external = false;
      e.written = false;  // the temporary, if any, is rewritten at commit
      return;
    }
  }
  Entry e;
  e.name = name;
  e.contents = std::move(contents);
  files_.push_back(std::move(e));
}

void OutputFiles::add_json(const std::string& name, const nlohmann::json& value) {
  add(name, value.dump(2) + "\n");
}

void OutputFiles::add_csv(const std::string& name, const CsvTable& table) {
  add(name, table.to_string());
}

std::string OutputFiles::temporary(const std::string& name) const {
  return std::string(kTempPrefix) + std::to_string(::getpid()) + "." + name;
}

namespace {

std::string reason() { return std::strerror(errno); }

void write_all(const std::string& path, const std::string& contents) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write '" + path + "': " + reason());
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = reason();
      ::close(fd);
      ::unlink(path.c_str());
      throw std::runtime_error("cannot write '" + path + "': " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    const std::string why = reason();
    ::unlink(path.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + why);
  }
}

// Temporaries of earlier versions (NAME.tmp.PID, plot.py's NAME.tmp.png) of
// the files this directory's runs write.
bool is_legacy_temporary(const std::string& entry, const std::set<std::string>& names) {
  for (const std::string& name : names) {
    if (entry.size() <= name.size() + 5 || entry.compare(0, name.size(), name) != 0) continue;
    const std::string rest = entry.substr(name.size());
    if (rest == ".tmp.png") return true;
    if (rest.compare(0, 5, ".tmp.") == 0 &&
        rest.find_first_not_of("0123456789", 5) == std::string::npos) {
      return true;
    }
  }
  return false;
}

}  // namespace

void OutputFiles::write_temporary(Entry& e) {
  if (e.written) return;
  const std::string path = directory_->file(temporary(e.name));
  if (e.slot < 0) e.slot = signal_cleanup::add(path);
  write_all(path, e.contents);
  e.written = true;
}

void OutputFiles::discard(Entry& e) {
  if (e.written || e.external || e.slot >= 0) {
    if (directory_) ::unlink(directory_->file(temporary(e.name)).c_str());
  }
  signal_cleanup::release(e.slot);
  e.slot = -1;
  e.written = false;
}

std::string OutputFiles::draw(const std::vector<PlotFigure>& figures) {
  OutputDirectory& dir = open();
  try {
    for (Entry& e : files_) write_temporary(e);
  } catch (...) {
    for (Entry& e : files_) discard(e);
    throw;
  }
  // The figures as the plot script sees them: temporaries in, temporaries out.
  std::vector<PlotFigure> staged = figures;
  for (PlotFigure& f : staged) {
    const std::string why = check_output_name(f.png);
    if (!why.empty()) throw std::invalid_argument("plot file name '" + f.png + "' " + why);
    f.png = temporary(f.png);
    for (PlotPanel& p : f.panels) p.csv = temporary(p.csv);
  }
  std::vector<int> slots;
  for (const PlotFigure& f : staged) slots.push_back(signal_cleanup::add(dir.file(f.png)));
  const std::string why = render_plots(dir.path(), staged);
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const std::string png = dir.file(staged[i].png);
    struct stat st;
    const bool drawn = why.empty() && ::stat(png.c_str(), &st) == 0 && S_ISREG(st.st_mode);
    if (!drawn) {
      ::unlink(png.c_str());
      signal_cleanup::release(slots[i]);
      continue;
    }
    auto it = std::find_if(files_.begin(), files_.end(),
                           [&](const Entry& e) { return e.name == figures[i].png; });
    if (it == files_.end()) it = files_.insert(files_.end(), Entry{figures[i].png, "", false, false, -1});
    signal_cleanup::release(it->slot);
    it->contents.clear();
    it->external = true;
    it->written = true;
    it->slot = slots[i];
  }
  return why;
}

void OutputFiles::commit() {
  OutputDirectory& dir = open();
  std::set<std::string> names;
  for (const Entry& e : files_) names.insert(e.name);
  try {
    // Nothing is renamed unless every rename can succeed.
    for (const Entry& e : files_) {
      struct stat st;
      if (::lstat(dir.file(e.name).c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
        throw std::runtime_error("cannot write '" + dir.file(e.name) + "': a directory of that name is in the way");
      }
    }
    for (Entry& e : files_) write_temporary(e);
  } catch (...) {
    for (Entry& e : files_) discard(e);
    throw;
  }
  const std::vector<std::string> previous = dir.previous_files();
  std::set<std::string> listed(previous.begin(), previous.end());
  listed.insert(names.begin(), names.end());
  {
    signal_cleanup::Block hold;
    // First the union: should the process die half-way, the next run still
    // knows every file that may be ours.
    dir.record(std::vector<std::string>(listed.begin(), listed.end()));
    for (Entry& e : files_) {
      const std::string from = dir.file(temporary(e.name));
      const std::string to = dir.file(e.name);
      if (::rename(from.c_str(), to.c_str()) != 0) {
        const std::string why = reason();
        for (Entry& rest : files_) discard(rest);
        throw std::runtime_error("cannot rename '" + from + "' to '" + to + "': " + why);
      }
      signal_cleanup::release(e.slot);
      e.slot = -1;
      e.written = false;
      e.external = false;
    }
    for (const std::string& old : previous) {
      if (names.count(old)) continue;
      struct stat st;
      const std::string path = dir.file(old);
      if (::lstat(path.c_str(), &st) == 0 && (S_ISREG(st.st_mode) || S_ISLNK(st.st_mode))) {
        ::unlink(path.c_str());
      }
    }
    std::set<std::string> ours = names;
    ours.insert(previous.begin(), previous.end());
    if (DIR* d = ::opendir(dir.path().c_str())) {
      std::vector<std::string> legacy;
      while (const dirent* entry = ::readdir(d)) {
        if (is_legacy_temporary(entry->d_name, ours)) legacy.push_back(entry->d_name);
      }
      ::closedir(d);
      for (const std::string& name : legacy) ::unlink(dir.file(name).c_str());
    }
    dir.record(std::vector<std::string>(names.begin(), names.end()));
  }
  dir.set_committed();
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::filesystem::path p(path);
  const std::string tmp =
      (p.parent_path() / (std::string(kTempPrefix) + std::to_string(::getpid()) + "." + p.filename().string()))
          .string();
  const int slot = signal_cleanup::add(tmp);
  try {
    write_all(tmp, contents);
  } catch (...) {
    signal_cleanup::release(slot);
    throw;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = reason();
    ::unlink(tmp.c_str());
    signal_cleanup::release(slot);
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + why);
  }
  signal_cleanup::release(slot);
}

}  // namespace driver
