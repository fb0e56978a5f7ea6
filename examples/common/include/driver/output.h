#pragma once
// Result files of a driver run. Files are staged in memory and written by
// commit(): each goes to a temporary name in the output directory and is
// renamed into place, so a killed run never leaves a half-written file.

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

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
  explicit OutputFiles(std::string directory) : directory_(std::move(directory)) {}
  void add(const std::string& name, std::string contents);
  void add_json(const std::string& name, const nlohmann::json& value);
  void add_csv(const std::string& name, const CsvTable& table);
  // Creates the directory and writes every staged file atomically.
  // Throws std::runtime_error naming the file on an I/O failure.
  void commit() const;
  const std::string& directory() const { return directory_; }

 private:
  std::string directory_;
  std::vector<std::pair<std::string, std::string>> files_;
};

// Writes `contents` to `path` through a temporary file and a rename.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace driver
