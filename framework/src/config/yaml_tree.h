#pragma once
// A YAML document as the config layer needs it: every node remembers where it was written,
// quoted scalars stay strings, and duplicate map keys are kept so that we can report them
// (yaml-cpp silently accepts them). Private to framework/src/config; no yaml-cpp types leak.
#include <string>
#include <utility>
#include <vector>

#include "homesight/error.h"
#include "homesight/json.h"

namespace homesight::config {

struct YNode {
  enum class Kind { Null, Scalar, Seq, Map };
  Kind kind = Kind::Null;
  std::string text;     // Scalar: the text as written (after ${var} substitution)
  bool quoted = false;  // quoted, block or !!str scalar: always a string
  SourceLocation loc;
  int file = -1;                                 // index of the file it came from (for ${here}); -1 = the command line
  std::vector<YNode> items;                      // Seq
  std::vector<std::pair<YNode, YNode>> entries;  // Map, document order, duplicates kept

  bool is_null() const { return kind == Kind::Null; }
  bool is_scalar() const { return kind == Kind::Scalar; }
  bool is_seq() const { return kind == Kind::Seq; }
  bool is_map() const { return kind == Kind::Map; }
  // The value of the first entry with this key, or nullptr.
  const YNode* find(const std::string& key) const;
  YNode* find(const std::string& key);
  const YNode* find_key(const std::string& key) const;  // the key node itself
};

// The offset of the first byte of `s` that is not part of well-formed UTF-8 (overlong forms,
// surrogates and code points past U+10FFFF included), or npos when it is all valid.
std::size_t invalid_utf8_at(const std::string& s);
// `s` with every such byte replaced by '?' (for showing it in a message).
std::string utf8_safe(const std::string& s);

// How much YAML one pipeline load may hold once aliases are expanded (every use of an alias
// counts what it names again), over the main file, its includes and --set values together. A
// 565-byte "billion laughs" file (10 levels of 9 aliases) otherwise expands to 3.5e9 nodes.
inline constexpr std::size_t kMaxYamlNodes = 1000000;
inline constexpr std::size_t kMaxYamlScalarBytes = std::size_t(64) << 20;  // 64 MiB of scalar text
struct YamlBudget {
  std::size_t nodes = 0, scalar_bytes = 0;
};

// Parse YAML text (the first document). Text that is not UTF-8 is a located error (JSON, which
// parameters and results become, holds only UTF-8). On a syntax error adds a diagnostic and returns false.
// An alias of a node that contains it (a recursive structure), or text that expands past the
// budget, is a located error; nothing is expanded before the size is known.
bool parse_yaml(const std::string& text, const std::string& file, int file_index, YNode& out,
                std::vector<Diagnostic>& diagnostics, YamlBudget* budget = nullptr);

// YAML 1.2 core-schema typing of one scalar; quoted scalars are strings.
Json scalar_to_json(const std::string& text, bool quoted);
// The whole subtree as JSON (for duplicate keys the first wins; report them separately).
Json to_json(const YNode& n);

// Appends `key: value` to a JSON object without looking `key` up (Json is ordered_json, whose
// lookups scan every entry: filling a map of n keys by operator[] takes n^2 / 2 comparisons).
// The caller makes sure `key` is not there yet.
void append_entry(Json& object, const std::string& key, Json value);

// Report every duplicate key in every map below `n`. Maps whose path (keys from the root,
// joined by '/') is listed in `skip` are not checked themselves (their caller reports
// duplicates with a better message), but their values are.
void check_duplicate_keys(const YNode& n, std::vector<Diagnostic>& diagnostics,
                          const std::vector<std::string>& skip = {}, const std::string& path = "");

// "string \"abc\"", "int 5", "float 2.5", "bool true", "null", "a list", "a map".
std::string describe_json(const Json& j);
std::string describe(const YNode& n);

// Set every location in the subtree (for values that came from the command line).
void relocate(YNode& n, const SourceLocation& loc, int file);

// A float that reads back as the same double and as a float (never "2": "2.0"); .inf/.nan.
std::string format_float(double v);
// A number without trailing noise, for messages and ranges ("-1000", "0.5").
std::string format_number(double v);

}  // namespace homesight::config
