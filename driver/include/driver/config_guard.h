#pragma once
// Limits checked on a config text before toml++ parses it. toml++ builds
// nested tables recursively, so a header such as [a.a.a. ... .a] with tens
// of thousands of components overflows the stack (SIGSEGV) inside the
// parser; no real config comes near these limits.

#include <cstddef>
#include <string>

namespace driver {

constexpr std::size_t kMaxConfigBytes = 1 << 20;  // 1 MiB: configs are a few hundred bytes
constexpr int kMaxConfigDepth = 32;               // tables, dotted keys, arrays, inline tables

// The deepest nesting the text would build: each dotted-key component,
// table header component, array and inline table adds a level. Strings and
// comments are skipped; a malformed text gets a bound for the part toml++
// would accept before its first error.
int config_nesting_depth(const std::string& text);

// Empty if `text` is within the limits, else what is wrong, e.g.
// "nests 40000 levels deep (at most 32: tables, dotted keys, arrays)".
std::string check_config_limits(const std::string& text);

}  // namespace driver
