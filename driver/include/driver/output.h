#pragma once
// Result files of a driver run. Files are staged in memory; commit() writes
// every one to a temporary in the output directory first, and only when all
// are written renames them into place together (with the signals held back),
// then removes what the previous run wrote and this one did not. So the
// directory holds one run's results: never a half-written file, never
// results.json without results.csv, never a stale plot beside new data.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "driver/output_directory.h"
#include "driver/plot.h"

namespace driver {

// Column-oriented CSV table with a header row.
class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}
  // Appends one row; its size must equal the number of columns.
  void add_row(const std::vector<double>& row);
  std::string to_string() const;
  std::size_t rows() const { return rows_.size(); }

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

class OutputFiles {
 public:
  // Into a directory a driver opened before solving (locked, checked).
  explicit OutputFiles(OutputDirectory& directory);
  // Opens `directory` itself at the first draw() or commit().
  explicit OutputFiles(std::string directory);
  // Removes the temporaries of a draw() that was not committed.
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  // A second file of the same name replaces the first. Throws
  // std::invalid_argument for a name check_output_name() refuses.
  void add(const std::string& name, std::string contents);
  void add_json(const std::string& name, const nlohmann::json& value);
  void add_csv(const std::string& name, const CsvTable& table);
  // Writes the staged files to their temporaries and draws `figures` from
  // them into temporary PNGs, which commit() publishes with the rest.
  // Best effort: returns "" or why no plots were drawn.
  std::string draw(const std::vector<PlotFigure>& figures);
  // Publishes every file (see the top of this header) and records them in
  // the directory's manifest. Throws std::runtime_error naming the file,
  // with the system's reason, on an I/O failure; no temporary is left.
  void commit();
  const std::string& directory() const { return name_; }

 private:
  struct Entry {
    std::string name;
    std::string contents;
    bool external = false;  // written by the plot script, not from contents
    bool written = false;   // the temporary holds the current contents
    int slot = -1;          // signal_cleanup slot of the temporary
  };
  OutputDirectory& open();
  std::string temporary(const std::string& name) const;
  void write_temporary(Entry& entry);
  void discard(Entry& entry);

  std::string name_;
  OutputDirectory* directory_ = nullptr;
  std::unique_ptr<OutputDirectory> owned_;
  std::vector<Entry> files_;
};

// Writes `contents` to `path` through a temporary file and a rename.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace driver
