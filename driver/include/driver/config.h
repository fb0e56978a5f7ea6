#pragma once
// Strict reading of a driver's TOML config file: every key must be known,
// of the right type and in range, or a ConfigError names it. Defaults are
// the caller's: a key missing from the file keeps the built-in value.

#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace driver {

// A user mistake in the command line or config file (exit code 2).
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Config {
 public:
  // Empty config: every read returns its default.
  Config() = default;
  // Parses `path`; throws ConfigError when it is missing, not a file
  // (e.g. a directory), unreadable (with the system's reason), larger or
  // nested deeper than config_guard.h allows, or malformed.
  static Config load(const std::string& path);
  static Config parse(const std::string& text, const std::string& source = "<string>");

  // Each reader overwrites `value` when `key` (dotted path of bare names:
  // "mission.liftoff_mass_kg" is table mission, key liftoff_mass_kg) is
  // present and valid, and throws ConfigError naming the key otherwise.
  // Ranges are closed.
  void read(const std::string& key, double& value,
            double min = -1e300, double max = 1e300);
  void read_positive(const std::string& key, double& value);
  void read(const std::string& key, int& value, int min = -1000000000, int max = 1000000000);
  void read(const std::string& key, bool& value);
  void read(const std::string& key, std::string& value,
            const std::vector<std::string>& allowed = {});
  void read(const std::string& key, std::vector<double>& value,
            std::optional<std::size_t> size = std::nullopt);
  // A list of strings, each from `allowed` when that is not empty, without
  // repetitions, at least one.
  void read(const std::string& key, std::vector<std::string>& value,
            const std::vector<std::string>& allowed);
  // True if `key` is present (marks it as known).
  bool has(const std::string& key);
  // Throws ConfigError listing keys that no reader asked for. Keys are
  // compared component by component, so a quoted key holding a dot
  // ("mission.liftoff_mass_kg" = 1 at the top level) is unknown, and so is
  // a table of an unknown name even when it is empty.
  void reject_unknown_keys() const;

  const std::string& source() const { return source_; }

 private:
  const toml::node* find(const std::string& key);
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  toml::table table_;
  std::string source_;
  std::set<std::vector<std::string>> known_;  // keys asked for, split into components
};

}  // namespace driver
