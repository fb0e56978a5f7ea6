#include "driver/config.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace driver {
namespace {

void collect_leaf_keys(const toml::table& table, const std::string& prefix,
                       std::vector<std::string>& out) {
  for (const auto& [k, node] : table) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = node.as_table()) {
      collect_leaf_keys(*sub, key, out);
    } else {
      out.push_back(key);
    }
  }
}

std::string format_range(double min, double max) {
  std::ostringstream s;
  s << "[" << min << ", " << max << "]";
  return s.str();
}

}  // namespace

Config Config::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open config file '" + path + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), path);
}

Config Config::parse(const std::string& text, const std::string& source) {
  Config config;
  config.source_ = source;
  try {
    config.table_ = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << "malformed config file '" << source << "' at line " << e.source().begin.line
      << ", column " << e.source().begin.column << ": " << e.description();
    throw ConfigError(s.str());
  }
  return config;
}

const toml::node* Config::find(const std::string& key) {
  known_.insert(key);
  return table_.at_path(key).node();
}

void Config::fail(const std::string& key, const std::string& what) const {
  throw ConfigError("config '" + source_ + "': key '" + key + "' " + what);
}

bool Config::has(const std::string& key) { return find(key) != nullptr; }

void Config::read(const std::string& key, double& value, double min, double max) {
  const toml::node* node = find(key);
  if (!node) return;
  double v;
  if (auto d = node->value_exact<double>()) {
    v = *d;
  } else if (auto i = node->value_exact<int64_t>()) {
    v = static_cast<double>(*i);
  } else {
    fail(key, "must be a number");
  }
  if (!std::isfinite(v)) fail(key, "must be finite");
  if (v < min || v > max) fail(key, "must lie in " + format_range(min, max));
  value = v;
}

void Config::read_positive(const std::string& key, double& value) {
  const toml::node* node = find(key);
  if (!node) return;
  double v = value;
  read(key, v);
  if (!(v > 0)) fail(key, "must be positive");
  value = v;
}

void Config::read(const std::string& key, int& value, int min, int max) {
  const toml::node* node = find(key);
  if (!node) return;
  auto i = node->value_exact<int64_t>();
  if (!i) fail(key, "must be an integer");
  if (*i < min || *i > max) fail(key, "must lie in " + format_range(min, max));
  value = static_cast<int>(*i);
}

void Config::read(const std::string& key, bool& value) {
  const toml::node* node = find(key);
  if (!node) return;
  auto b = node->value_exact<bool>();
  if (!b) fail(key, "must be true or false");
  value = *b;
}

void Config::read(const std::string& key, std::string& value,
                  const std::vector<std::string>& allowed) {
  const toml::node* node = find(key);
  if (!node) return;
  auto s = node->value_exact<std::string>();
  if (!s) fail(key, "must be a string");
  if (!allowed.empty()) {
    bool ok = false;
    std::string list;
    for (const auto& a : allowed) {
      ok = ok || a == *s;
      list += (list.empty() ? "" : ", ") + a;
    }
    if (!ok) fail(key, "is '" + *s + "'; allowed: " + list);
  }
  value = *s;
}

void Config::read(const std::string& key, std::vector<double>& value,
                  std::optional<std::size_t> size) {
  const toml::node* node = find(key);
  if (!node) return;
  const auto* array = node->as_array();
  if (!array) fail(key, "must be an array of numbers");
  std::vector<double> out;
  for (const auto& element : *array) {
    if (auto d = element.value_exact<double>()) {
      out.push_back(*d);
    } else if (auto i = element.value_exact<int64_t>()) {
      out.push_back(static_cast<double>(*i));
    } else {
      fail(key, "must be an array of numbers");
    }
    if (!std::isfinite(out.back())) fail(key, "must hold finite numbers");
  }
  if (size && out.size() != *size) {
    fail(key, "must have " + std::to_string(*size) + " elements, has " +
                  std::to_string(out.size()));
  }
  value = out;
}

void Config::reject_unknown_keys() const {
  std::vector<std::string> keys;
  collect_leaf_keys(table_, "", keys);
  std::string unknown;
  for (const auto& k : keys) {
    // A key is known if it, or an enclosing table, was asked for.
    bool known = false;
    for (std::string prefix = k;; ) {
      if (known_.count(prefix)) { known = true; break; }
      const auto dot = prefix.rfind('.');
      if (dot == std::string::npos) break;
      prefix.resize(dot);
    }
    if (!known) unknown += (unknown.empty() ? "" : ", ") + k;
  }
  if (!unknown.empty()) {
    throw ConfigError("config '" + source_ + "': unknown key(s): " + unknown);
  }
}

}  // namespace driver
