#include "driver/config_guard.h"

#include <algorithm>
#include <vector>

namespace driver {
namespace {

// Index just past the string starting at text[i] (a quote). Multi-line
// strings ("""...""" and '''...''') may end with up to two extra quotes;
// single-line ones stop at a newline when unterminated (toml++ fails there).
std::size_t skip_string(const std::string& text, std::size_t i) {
  const char q = text[i];
  const std::size_t n = text.size();
  const bool basic = q == '"';
  if (text.compare(i, 3, std::string(3, q)) == 0) {
    std::size_t j = i + 3;
    while (j < n) {
      if (basic && text[j] == '\\') {
        j += 2;
      } else if (text.compare(j, 3, std::string(3, q)) == 0) {
        j += 3;
        for (int extra = 0; extra < 2 && j < n && text[j] == q; ++extra) ++j;
        return j;
      } else {
        ++j;
      }
    }
    return n;
  }
  std::size_t j = i + 1;
  while (j < n && text[j] != '\n') {
    if (basic && text[j] == '\\') {
      j += 2;
      continue;
    }
    if (text[j] == q) return j + 1;
    ++j;
  }
  return std::min(j, n);
}

std::size_t skip_comment(const std::string& text, std::size_t i) {
  const std::size_t end = text.find('\n', i);
  return end == std::string::npos ? text.size() : end;
}

}  // namespace

int config_nesting_depth(const std::string& text) {
  struct Frame {
    char kind;  // '[' array, '{' inline table
    int depth;  // depth of the container itself
  };
  enum class Mode { kKey, kHeader, kValue };
  std::vector<Frame> stack;
  Mode mode = Mode::kKey;
  int base = 0;            // depth of the current [table] / [[array]] element
  int components = 1;      // of the key or header being read
  bool key_started = false;
  bool array_header = false;
  int value_depth = 0;     // depth of the value being read
  int max_depth = 0;
  const std::size_t n = text.size();

  auto owner = [&] { return stack.empty() ? base : stack.back().depth; };
  auto start_key = [&] {
    mode = Mode::kKey;
    components = 1;
    key_started = false;
  };
  auto close = [&](char kind) {
    if (!stack.empty() && stack.back().kind == kind) stack.pop_back();
    mode = Mode::kValue;  // the container was a value; what follows is ',', a closer or a newline
    if (!stack.empty() && stack.back().kind == '[') value_depth = stack.back().depth + 1;
  };

  std::size_t i = 0;
  while (i < n) {
    const char c = text[i];
    if (c == '#') {
      i = skip_comment(text, i);
      continue;
    }
    if (c == '"' || c == '\'') {
      if (mode == Mode::kKey) key_started = true;
      i = skip_string(text, i);
      continue;
    }
    switch (mode) {
      case Mode::kKey:
        if (c == '\n') {
          if (stack.empty()) start_key();
        } else if (c == '.') {
          ++components;
        } else if (c == '=') {
          value_depth = owner() + components;
          max_depth = std::max(max_depth, value_depth);
          mode = Mode::kValue;
        } else if (c == '[' && !key_started && stack.empty()) {
          mode = Mode::kHeader;
          components = 1;
          array_header = i + 1 < n && text[i + 1] == '[';
          if (array_header) ++i;
        } else if (c == '}') {
          close('{');
        } else if (c != ' ' && c != '\t' && c != '\r' && c != ',') {
          key_started = true;
        }
        break;
      case Mode::kHeader:
        if (c == '.') {
          ++components;
        } else if (c == ']') {
          base = components + (array_header ? 1 : 0);
          max_depth = std::max(max_depth, base);
          if (array_header && i + 1 < n && text[i + 1] == ']') ++i;
          mode = Mode::kValue;  // only a comment or the newline may follow
          value_depth = base;
        } else if (c == '\n') {
          start_key();
        }
        break;
      case Mode::kValue:
        if (c == '\n') {
          if (stack.empty()) start_key();
        } else if (c == '[') {
          stack.push_back({'[', value_depth});
          max_depth = std::max(max_depth, value_depth + 1);
          value_depth += 1;
        } else if (c == '{') {
          stack.push_back({'{', value_depth});
          start_key();
        } else if (c == ']') {
          close('[');
        } else if (c == '}') {
          close('{');
        } else if (c == ',' && !stack.empty()) {
          if (stack.back().kind == '[') {
            value_depth = stack.back().depth + 1;
          } else {
            start_key();
          }
        }
        break;
    }
    ++i;
  }
  return max_depth;
}

std::string check_config_limits(const std::string& text) {
  if (text.size() > kMaxConfigBytes) {
    return "is " + std::to_string(text.size()) + " bytes (at most " + std::to_string(kMaxConfigBytes) +
           ")";
  }
  const int depth = config_nesting_depth(text);
  if (depth > kMaxConfigDepth) {
    return "nests " + std::to_string(depth) + " levels deep (at most " + std::to_string(kMaxConfigDepth) +
           " levels of tables, dotted keys, arrays and inline tables)";
  }
  return "";
}

}  // namespace driver
