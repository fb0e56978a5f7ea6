#include "driver/config.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "driver/config_guard.h"

namespace driver {
namespace {

using Path = std::vector<std::string>;

Path split_key(const std::string& key) {
  Path out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = key.find('.', start);
    out.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return out;
    start = dot + 1;
  }
}

bool is_bare(const std::string& s) {
  if (s.empty()) return false;
  for (unsigned char c : s) {
    if (!(std::isalnum(c) || c == '_' || c == '-')) return false;
  }
  return true;
}

// A key as it would be written in the file: bare components as they are,
// others quoted (so "a.b" at the top level never reads like table a, key b).
std::string display_key(const Path& path) {
  std::string out;
  for (const std::string& part : path) {
    if (!out.empty()) out += '.';
    if (is_bare(part)) {
      out += part;
      continue;
    }
    out += '"';
    for (unsigned char c : part) {
      if (c == '"' || c == '\\') {
        out += '\\';
        out += static_cast<char>(c);
      } else if (c < 0x20 || c == 0x7f) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "\\u%04x", c);
        out += hex;
      } else {
        out += static_cast<char>(c);
      }
    }
    out += '"';
  }
  return out;
}

bool is_prefix(const Path& prefix, const Path& path) {
  return prefix.size() <= path.size() && std::equal(prefix.begin(), prefix.end(), path.begin());
}

struct Leaf {
  Path path;
  bool empty_table;
};

// Leaf keys, and tables without keys (an empty [typo] is still a typo).
// The recursion is bounded by kMaxConfigDepth.
void collect_leaf_keys(const toml::table& table, Path& prefix, std::vector<Leaf>& out) {
  for (const auto& [k, node] : table) {
    prefix.emplace_back(k.str());
    const auto* sub = node.as_table();
    if (sub && !sub->empty()) {
      collect_leaf_keys(*sub, prefix, out);
    } else {
      out.push_back({prefix, sub != nullptr});
    }
    prefix.pop_back();
  }
}

std::string format_range(double min, double max) {
  std::ostringstream s;
  s << "[" << min << ", " << max << "]";
  return s.str();
}

// Reads at most kMaxConfigBytes + 1 bytes, so /dev/zero or a huge file ends
// with an error instead of exhausting memory.
std::string read_config_text(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    throw ConfigError("cannot open config file '" + path + "': " + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) {
    throw ConfigError("config file '" + path + "' is a directory; give a TOML file");
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw ConfigError("cannot open config file '" + path + "': " + std::strerror(errno));
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      const int err = errno;
      ::close(fd);
      throw ConfigError("cannot read config file '" + path + "': " + std::strerror(err));
    }
    if (got == 0) break;
    text.append(buffer, static_cast<std::size_t>(got));
    if (text.size() > kMaxConfigBytes) break;
  }
  ::close(fd);
  if (text.size() > kMaxConfigBytes) {
    throw ConfigError("config file '" + path + "' is larger than " + std::to_string(kMaxConfigBytes) +
                      " bytes; a config is a short TOML file");
  }
  return text;
}

}  // namespace

Config Config::load(const std::string& path) { return parse(read_config_text(path), path); }

Config Config::parse(const std::string& text, const std::string& source) {
  // Before toml++ sees it: its recursive table building crashes on deep nesting.
  const std::string limits = check_config_limits(text);
  if (!limits.empty()) throw ConfigError("config file '" + source + "' " + limits);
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
  const Path path = split_key(key);
  known_.insert(path);
  // Component by component: toml++'s at_path() would also read "[0]" as an index.
  const toml::table* table = &table_;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const toml::node* node = table->get(path[i]);
    if (!node) return nullptr;
    table = node->as_table();
    if (!table) fail(display_key(Path(path.begin(), path.begin() + i + 1)), "must be a table");
  }
  return table->get(path.back());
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

void Config::read(const std::string& key, std::vector<std::string>& value,
                  const std::vector<std::string>& allowed) {
  const toml::node* node = find(key);
  if (!node) return;
  const auto* array = node->as_array();
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  if (!array || array->empty()) fail(key, "must be a non-empty array of strings from: " + list);
  std::vector<std::string> out;
  for (const auto& element : *array) {
    auto s = element.value_exact<std::string>();
    if (!s) fail(key, "must be an array of strings");
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), *s) == allowed.end()) {
      fail(key, "holds '" + *s + "'; allowed: " + list);
    }
    if (std::find(out.begin(), out.end(), *s) != out.end()) fail(key, "names '" + *s + "' twice");
    out.push_back(*s);
  }
  value = out;
}

void Config::reject_unknown_keys() const {
  std::vector<Leaf> leaves;
  Path prefix;
  collect_leaf_keys(table_, prefix, leaves);
  std::string unknown;
  for (const Leaf& leaf : leaves) {
    // Known if it, or an enclosing table, was asked for; an empty table is
    // known if a key inside it was.
    const bool known = std::any_of(known_.begin(), known_.end(), [&](const Path& asked) {
      return is_prefix(asked, leaf.path) || (leaf.empty_table && is_prefix(leaf.path, asked));
    });
    if (!known) unknown += (unknown.empty() ? "" : ", ") + display_key(leaf.path);
  }
  if (!unknown.empty()) {
    throw ConfigError("config '" + source_ + "': unknown key(s): " + unknown);
  }
}

}  // namespace driver
