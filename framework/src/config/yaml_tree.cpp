#include "config/yaml_tree.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <string_view>
#include <unordered_set>

#include "homesight/runtime/graph.h"

namespace homesight::config {

const YNode* YNode::find(const std::string& key) const {
  for (const auto& [k, v] : entries)
    if (k.text == key) return &v;
  return nullptr;
}
YNode* YNode::find(const std::string& key) {
  for (auto& [k, v] : entries)
    if (k.text == key) return &v;
  return nullptr;
}
const YNode* YNode::find_key(const std::string& key) const {
  for (const auto& [k, v] : entries)
    if (k.text == key) return &k;
  return nullptr;
}

namespace {

// Deeper than any sane pipeline; stops alias loops and hostile input from exhausting the stack.
constexpr int kMaxDepth = 200;

SourceLocation location_of(const YAML::Mark& m, const std::string& file, const SourceLocation& fallback) {
  if (m.line < 0 || m.column < 0) return fallback;
  return SourceLocation{file, m.line + 1, m.column + 1};
}

bool is_str_tag(const std::string& tag) { return tag == "!" || tag == "tag:yaml.org,2002:str" || tag == "!!str"; }

struct Converter {
  const std::string& file;
  int file_index;
  std::vector<Diagnostic>& diags;
  bool too_deep = false;

  void convert(const YAML::Node& y, YNode& out, const SourceLocation& fallback, int depth) {
    out.file = file_index;
    out.loc = location_of(y.Mark(), file, fallback);
    if (depth > kMaxDepth) {
      if (!too_deep) diags.push_back({out.loc, "YAML nesting deeper than " + std::to_string(kMaxDepth) + " levels"});
      too_deep = true;
      return;
    }
    switch (y.Type()) {
      case YAML::NodeType::Undefined:
      case YAML::NodeType::Null:
        if (is_str_tag(y.Tag())) {
          out.kind = YNode::Kind::Scalar;
          out.quoted = true;
        } else {
          out.kind = YNode::Kind::Null;
        }
        return;
      case YAML::NodeType::Scalar:
        out.kind = YNode::Kind::Scalar;
        out.text = y.Scalar();
        out.quoted = is_str_tag(y.Tag());
        // Defence in depth: the text was UTF-8 and yaml-cpp refuses escapes outside Unicode, but
        // JSON (parameters, results) cannot hold anything else, so never let it through.
        if (invalid_utf8_at(out.text) != std::string::npos) {
          diags.push_back({out.loc, "not valid UTF-8 (an escape outside Unicode?): \"" + utf8_safe(out.text) + "\""});
          out.text = utf8_safe(out.text);
        }
        return;
      case YAML::NodeType::Sequence:
        out.kind = YNode::Kind::Seq;
        for (const auto& item : y) {
          out.items.emplace_back();
          convert(item, out.items.back(), out.loc, depth + 1);
        }
        return;
      case YAML::NodeType::Map:
        out.kind = YNode::Kind::Map;
        for (const auto& kv : y) {
          out.entries.emplace_back();
          auto& [k, v] = out.entries.back();
          convert(kv.first, k, out.loc, depth + 1);
          if (!k.is_scalar() && !k.is_null())
            diags.push_back({k.loc, "map keys must be plain names, not " + describe(k)});
          convert(kv.second, v, k.loc, depth + 1);
          // yaml-cpp marks an empty value (`key:`) at the next token, often on a later line:
          // the key is where the user should look.
          if (v.is_null() && v.loc.line != k.loc.line) v.loc = k.loc;
        }
        return;
    }
  }
};

bool full_match(const std::string& s, const std::regex& re) { return std::regex_match(s, re); }

// A first pass over the parser's events that adds up what the document is once its aliases are
// expanded: each anchored node's size is recorded when it ends, and an alias adds that size. It
// is linear in the text, whatever the aliases multiply to.
class ExpansionCounter : public YAML::EventHandler {
 public:
  struct Exceeded {
    SourceLocation at;
    std::string message;
  };
  ExpansionCounter(const std::string& file, YamlBudget& budget) : file_(file), budget_(budget) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t a) override { leaf(m, a, 0); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t a, const std::string& value) override {
    leaf(m, a, value.size());
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t a) override {
    for (const Open& o : open_)
      if (o.anchor == a)
        throw Exceeded{at(m), "an alias inside the node it names (a recursive structure) is not allowed"};
    if (a >= sizes_.size()) return;  // yaml-cpp reports an unknown alias itself
    add(m, sizes_[a].first, sizes_[a].second);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override {
    start(m, a);
  }
  void OnSequenceEnd() override { end(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override {
    start(m, a);
  }
  void OnMapEnd() override { end(); }

 private:
  struct Open {
    YAML::anchor_t anchor;
    std::size_t nodes, bytes;  // the budget's counts when the collection started
  };
  SourceLocation at(const YAML::Mark& m) const { return location_of(m, file_, SourceLocation{file_, 0, 0}); }
  void add(const YAML::Mark& m, std::size_t nodes, std::size_t bytes) {
    budget_.nodes += nodes, budget_.scalar_bytes += bytes;
    if (budget_.nodes > kMaxYamlNodes)
      throw Exceeded{at(m), "the YAML expands to more than " + std::to_string(kMaxYamlNodes) +
                                " nodes (each use of an alias counts what it names again; that is the limit for a "
                                "pipeline and everything it includes)"};
    if (budget_.scalar_bytes > kMaxYamlScalarBytes)
      throw Exceeded{at(m), "the YAML expands to more than " + std::to_string(kMaxYamlScalarBytes >> 20) +
                                " MiB of text (each use of an alias counts what it names again; that is the limit "
                                "for a pipeline and everything it includes)"};
  }
  void record(YAML::anchor_t a, std::size_t nodes, std::size_t bytes) {
    if (a == YAML::NullAnchor) return;
    if (sizes_.size() <= a) sizes_.resize(a + 1);
    sizes_[a] = {nodes, bytes};
  }
  void leaf(const YAML::Mark& m, YAML::anchor_t a, std::size_t bytes) {
    add(m, 1, bytes);
    record(a, 1, bytes);
  }
  void start(const YAML::Mark& m, YAML::anchor_t a) {
    open_.push_back({a, budget_.nodes, budget_.scalar_bytes});
    add(m, 1, 0);
  }
  void end() {
    const Open o = open_.back();
    open_.pop_back();
    record(o.anchor, budget_.nodes - o.nodes, budget_.scalar_bytes - o.bytes);
  }

  const std::string& file_;
  YamlBudget& budget_;
  std::vector<Open> open_;
  std::vector<std::pair<std::size_t, std::size_t>> sizes_;  // by anchor id: nodes, scalar bytes
};

}  // namespace

namespace {
// The length of the well-formed UTF-8 sequence at s[i], or 0 (Unicode 15 table 3-7).
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n;
  unsigned char lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF)
    n = 2;
  else if (c >= 0xE0 && c <= 0xEF)
    n = 3, lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
  else if (c >= 0xF0 && c <= 0xF4)
    n = 4, lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
  else
    return 0;
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}
}  // namespace

std::size_t invalid_utf8_at(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_length(s, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string::npos;
}

std::string utf8_safe(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_length(s, i);
    out += n ? s.substr(i, n) : "?";
    i += n ? n : 1;
  }
  return out;
}

bool parse_yaml(const std::string& text, const std::string& file, int file_index, YNode& out,
                std::vector<Diagnostic>& diagnostics, YamlBudget* budget) {
  // YAML text is Unicode without C0 control characters but tab, LF and CR. Checked here, because
  // yaml-cpp would take NUL bytes for UTF-16/32 and invalid bytes through into JSON strings.
  std::size_t bad = invalid_utf8_at(text);
  for (std::size_t i = 0; i < text.size() && i < bad; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') bad = i;
  }
  if (bad != std::string::npos) {
    const auto c = static_cast<unsigned char>(text[bad]);
    const std::size_t line_start = bad == 0 ? 0 : text.rfind('\n', bad - 1) + 1;  // npos + 1 == 0
    const int line =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(bad), '\n'));
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", c);
    diagnostics.push_back({SourceLocation{file, line, static_cast<int>(bad - line_start) + 1},
                           c < 0x20
                               ? std::string("control character ") + byte + " is not allowed in YAML"
                               : std::string("not valid UTF-8 (byte ") + byte + "): pipeline files are UTF-8 text"});
    return false;
  }
  YamlBudget own;
  YAML::Node root;
  try {
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      ExpansionCounter counter(file, budget ? *budget : own);
      parser.HandleNextDocument(counter);
    }
    root = YAML::Load(text);
  } catch (const ExpansionCounter::Exceeded& e) {
    diagnostics.push_back({e.at, e.message});
    return false;
  } catch (const YAML::Exception& e) {  // ParserException and the others (an undefined alias) alike
    SourceLocation loc{file, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0};
    diagnostics.push_back({loc, "YAML syntax error: " + e.msg});
    return false;
  }
  out = YNode{};
  std::size_t before = diagnostics.size();
  Converter c{file, file_index, diagnostics};
  c.convert(root, out, SourceLocation{file, 1, 1}, 0);
  return diagnostics.size() == before;
}

Json scalar_to_json(const std::string& s, bool quoted) {
  if (quoted) return s;
  static const std::regex dec_int("[-+]?[0-9]+");
  static const std::regex oct_int("0o[0-7]+");
  static const std::regex hex_int("0x[0-9a-fA-F]+");
  static const std::regex flt("[-+]?(\\.[0-9]+|[0-9]+(\\.[0-9]*)?)([eE][-+]?[0-9]+)?");
  static const std::regex inf("[-+]?\\.(inf|Inf|INF)");
  static const std::regex nan("\\.(nan|NaN|NAN)");
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return nullptr;
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  if (full_match(s, dec_int)) {
    errno = 0;
    long long v = std::strtoll(s.c_str(), nullptr, 10);
    if (errno != ERANGE) return v;
    return std::strtod(s.c_str(), nullptr);  // too big for an int: keep its magnitude
  }
  if (full_match(s, oct_int) || full_match(s, hex_int)) {
    errno = 0;
    long long v = std::strtoll(s.c_str() + 2, nullptr, s[1] == 'o' ? 8 : 16);
    if (errno != ERANGE) return v;
    return s;
  }
  if (full_match(s, flt)) return std::strtod(s.c_str(), nullptr);
  if (full_match(s, inf))
    return s[0] == '-' ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  if (full_match(s, nan)) return std::numeric_limits<double>::quiet_NaN();
  return s;
}

Json to_json(const YNode& n) {
  switch (n.kind) {
    case YNode::Kind::Null:
      return nullptr;
    case YNode::Kind::Scalar:
      return scalar_to_json(n.text, n.quoted);
    case YNode::Kind::Seq: {
      Json a = Json::array();
      for (const auto& item : n.items) a.push_back(to_json(item));
      return a;
    }
    case YNode::Kind::Map: {
      // Json is ordered_json, whose lookups scan its entries: appended directly, with a hash set
      // for the first-wins rule, a map of a million keys takes a second, not hours.
      Json o = Json::object();
      std::unordered_set<std::string_view> seen;
      for (const auto& [k, v] : n.entries)
        if (seen.insert(k.text).second) append_entry(o, k.text, to_json(v));
      return o;
    }
  }
  return nullptr;
}

void append_entry(Json& object, const std::string& key, Json value) {
  static_cast<Json::object_t::Container&>(object.get_ref<Json::object_t&>()).emplace_back(key, std::move(value));
}

void check_duplicate_keys(const YNode& n, std::vector<Diagnostic>& diagnostics, const std::vector<std::string>& skip,
                          const std::string& path) {
  if (n.is_seq()) {
    for (const auto& item : n.items) check_duplicate_keys(item, diagnostics, skip, path + "/*");
    return;
  }
  if (!n.is_map()) return;
  bool check = true;
  for (const auto& s : skip)
    if (s == path) check = false;
  std::map<std::string, SourceLocation> seen;
  for (const auto& [k, v] : n.entries) {
    if (check) {
      auto [it, fresh] = seen.emplace(k.text, k.loc);
      if (!fresh) diagnostics.push_back({k.loc, "duplicate key '" + k.text + "' (first at " + it->second.str() + ")"});
    }
    check_duplicate_keys(v, diagnostics, skip, path.empty() ? k.text : path + "/" + k.text);
  }
}

std::string describe_json(const Json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return std::string("bool ") + (j.get<bool>() ? "true" : "false");
  if (j.is_number_integer()) return "int " + j.dump();
  if (j.is_number_float()) return "float " + format_float(j.get<double>());
  if (j.is_string()) return "string " + Json(j.get<std::string>()).dump();
  if (j.is_array()) return "a list";
  return "a map";
}

std::string describe(const YNode& n) {
  if (n.is_seq()) return "a list";
  if (n.is_map()) return "a map";
  return describe_json(to_json(n));
}

void relocate(YNode& n, const SourceLocation& loc, int file) {
  n.loc = loc;
  n.file = file;
  for (auto& item : n.items) relocate(item, loc, file);
  for (auto& [k, v] : n.entries) {
    relocate(k, loc, file);
    relocate(v, loc, file);
  }
}

std::string format_float(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v < 0 ? "-.inf" : ".inf";
  // The shortest form that reads back exactly.
  char buf[64];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string format_number(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace homesight::config

namespace homesight {

Json yaml_to_json(const std::string& text, const std::string& file) {
  std::vector<Diagnostic> diags;
  config::YNode root;
  if (config::parse_yaml(text, file, -1, root, diags)) config::check_duplicate_keys(root, diags);
  if (!diags.empty()) throw ConfigErrors(std::move(diags));
  return config::to_json(root);
}

}  // namespace homesight
