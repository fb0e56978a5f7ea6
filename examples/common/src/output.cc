#include "driver/output.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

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

void OutputFiles::add(const std::string& name, std::string contents) {
  files_.emplace_back(name, std::move(contents));
}

void OutputFiles::add_json(const std::string& name, const nlohmann::json& value) {
  add(name, value.dump(2) + "\n");
}

void OutputFiles::add_csv(const std::string& name, const CsvTable& table) {
  add(name, table.to_string());
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
    out << contents;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write '" + tmp + "'");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
  }
}

void OutputFiles::commit() const {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) {
    throw std::runtime_error("cannot create output directory '" + directory_ + "': " + ec.message());
  }
  for (const auto& [name, contents] : files_) {
    write_file_atomically((std::filesystem::path(directory_) / name).string(), contents);
  }
}

}  // namespace driver
