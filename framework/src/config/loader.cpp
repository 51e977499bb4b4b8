// Parse and resolve: read the main file and its includes, substitute variables, merge the files
// (an including file wins over what it includes) and apply --set overrides.
#include "config/loader.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "config/emit.h"

namespace fs = std::filesystem;

namespace homesight::config {

namespace {

const std::vector<std::string> kMainKeys{"pipeline", "doc", "include", "vars", "sources", "nodes", "settings"};
const std::vector<std::string> kSettingsKeys{"on_error", "threads", "run_source", "fit_source"};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

bool is_identifier(const std::string& s) {
  static const std::regex re("[A-Za-z_][A-Za-z0-9_]*");
  return std::regex_match(s, re);
}

// Errors come out in the order a reader meets them: by file (main first), then line and column;
// then the command line's, in the order of its options.
std::vector<Diagnostic> sorted(std::vector<Diagnostic> diags, const std::vector<FileDoc>& files,
                               const LoadOptions& options) {
  std::vector<std::string> order;
  for (const auto& f : files) order.push_back(f.path);
  for (const auto& v : options.vars) order.push_back("--var " + v);
  for (const auto& s : options.sets) order.push_back("--set " + s);
  auto rank = [&](const Diagnostic& d) {
    return static_cast<std::size_t>(std::find(order.begin(), order.end(), d.location.file) - order.begin());
  };
  std::stable_sort(diags.begin(), diags.end(), [&](const Diagnostic& a, const Diagnostic& b) {
    auto ra = rank(a), rb = rank(b);
    if (ra != rb) return ra < rb;
    if (a.location.line != b.location.line) return a.location.line < b.location.line;
    return a.location.col < b.location.col;
  });
  // A set, not a scan of what is kept: a file can hold a million diagnostics.
  std::vector<Diagnostic> out;
  std::set<std::pair<std::string, std::string>> seen;
  for (auto& d : diags)
    if (seen.emplace(d.location.str(), d.message).second) out.push_back(std::move(d));
  return out;
}

}  // namespace

std::string read_pipeline_file(const std::string& path, std::string& out) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) return "no such file";
  if (ec) return ec.message();
  if (st.type() == fs::file_type::directory) return "it is a directory";
  if (st.type() != fs::file_type::regular) return "it is not a regular file (a FIFO, device or socket)";
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return ec.message();
  if (size > kMaxPipelineFileBytes)
    return "it has " + std::to_string(size) + " bytes, more than the " + std::to_string(kMaxPipelineFileBytes >> 20) +
           " MiB a pipeline file may have";
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::strerror(errno);
  out.assign(static_cast<std::size_t>(size), '\0');
  // It may have grown since: read no more than was checked.
  in.read(out.data(), static_cast<std::streamsize>(size));
  out.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) return "cannot read it";
  return "";
}

Loader::Loader(const Registry& registry, const LoadOptions& options)
    : registry_(registry), options_(options), vars_("", &file_dirs_, ""), include_vars_("", &file_dirs_, "") {}

Graph Loader::load(const std::string& text, const std::string& path) {
  std::error_code ec;
  cwd_ = fs::current_path(ec).string();
  const fs::path abs = fs::absolute(path, ec).lexically_normal();
  pipeline_dir_ = abs.parent_path().string();
  vars_ = Vars(pipeline_dir_, &file_dirs_, cwd_);
  include_vars_ = Vars(pipeline_dir_, &file_dirs_, cwd_);
  define_vars();  // --var only, for include paths

  std::vector<std::string> stack, shown;
  load_file(text, path, fs::weakly_canonical(abs, ec).string(), stack, shown);

  Graph g;
  g.file = path;
  if (!files_.empty()) {
    define_vars();
    collect();
    apply_sets();
    const std::size_t validation_start = diags_.size();
    validate(g);
    drop_follow_ups(validation_start);
  }
  if (!diags_.empty()) throw ConfigErrors(sorted(std::move(diags_), files_, options_));
  g.resolved_yaml = emit_resolved(g);
  return g;
}

// A scalar whose substitution failed keeps its "${...}" text; whatever validation then says
// about that text only repeats the problem (reported by substitution, or where the variable is
// defined). Drop validation's findings at such places.
void Loader::drop_follow_ups(std::size_t validation_start) {
  std::set<std::string> failed = vars_.failed_locations();
  failed.insert(include_vars_.failed_locations().begin(), include_vars_.failed_locations().end());
  std::vector<Diagnostic> kept;
  for (std::size_t i = 0; i < diags_.size(); ++i)
    if (i < validation_start || !failed.count(diags_[i].location.str())) kept.push_back(std::move(diags_[i]));
  diags_ = std::move(kept);
}

// ---------------------------------------------------------------- parse

void Loader::load_file(const std::string& text, const std::string& path, const std::string& canonical,
                       std::vector<std::string>& stack, std::vector<std::string>& shown_stack) {
  FileDoc f;
  f.path = path;
  std::error_code ec;
  f.dir = fs::absolute(path, ec).lexically_normal().parent_path().string();
  f.main = files_.empty();
  const int index = static_cast<int>(files_.size());
  if (!parse_yaml(text, path, index, f.root, diags_, &yaml_budget_)) return;
  if (!f.root.is_map() && !f.root.is_null()) {
    error(f.root.loc, "a pipeline file is a map of top-level keys (" + join(kMainKeys) + "), not " + describe(f.root));
    f.root = YNode{};
    f.shape_ok = false;
  }
  files_.push_back(std::move(f));
  file_dirs_.push_back(files_.back().dir);
  check_top_level(files_.back());

  stack.push_back(canonical);
  shown_stack.push_back(path);
  if (const YNode* inc = files_[index].root.find("include"); inc && !inc->is_null()) {
    std::vector<YNode> items;
    if (inc->is_scalar())
      items.push_back(*inc);
    else if (inc->is_seq())
      items = inc->items;
    else
      error(inc->loc, "'include' takes a file name or a list of file names, not " + describe(*inc));
    for (YNode& item : items) {
      if (!item.is_scalar()) {
        error(item.loc, "'include' entries are file names, not " + describe(item));
        continue;
      }
      if (!include_vars_.substitute(item, diags_)) continue;
      const fs::path rel(item.text);
      const fs::path target = rel.is_absolute() ? rel : fs::path(files_[index].dir) / rel;
      const std::string shown =
          (rel.is_absolute() ? rel : fs::path(path).parent_path() / rel).lexically_normal().string();
      const std::string canon = fs::weakly_canonical(target, ec).string();
      auto on_stack = std::find(stack.begin(), stack.end(), canon);
      if (on_stack != stack.end()) {
        std::string chain;
        for (auto i = shown_stack.begin() + (on_stack - stack.begin()); i != shown_stack.end(); ++i)
          chain += *i + " -> ";
        error(item.loc, "include cycle: " + chain + shown);
        continue;
      }
      if (++files_read_ >= kMaxPipelineFiles) {
        error(item.loc, "more than " + std::to_string(kMaxPipelineFiles) +
                            " pipeline files (each include counts every time it is included)");
        break;
      }
      std::string content;
      if (const std::string why = read_pipeline_file(target.string(), content); !why.empty()) {
        error(item.loc,
              "cannot read included file '" + shown + "'" +
                  (why == "no such file" ? " (no such file: " + target.lexically_normal().string() + ")" : ": " + why));
        continue;
      }
      load_file(content, shown, canon, stack, shown_stack);
    }
  }
  stack.pop_back();
  shown_stack.pop_back();
  post_.push_back(static_cast<std::size_t>(index));
}

void Loader::check_top_level(const FileDoc& f) {
  check_duplicate_keys(f.root, diags_, {"sources", "nodes"});
  for (const auto& [k, v] : f.root.entries) {
    if (std::find(kMainKeys.begin(), kMainKeys.end(), k.text) == kMainKeys.end()) {
      error(k.loc, "unknown top-level key '" + k.text + "'" + did_you_mean(k.text, kMainKeys) +
                       "; valid keys: " + join(kMainKeys));
    } else if (!f.main && k.text == "pipeline") {
      error(k.loc, "'pipeline' (the pipeline's name) may only be set in the main file, not in an included one");
    }
  }
}

// ---------------------------------------------------------------- resolve

void Loader::define_vars() {
  if (!files_.empty()) {
    for (std::size_t idx : post_) {
      const YNode* vars = files_[idx].root.find("vars");
      if (!vars || vars->is_null()) continue;
      if (!vars->is_map()) {
        error(vars->loc, "'vars' is a map of name: value, not " + describe(*vars));
        continue;
      }
      std::set<std::string> seen;
      for (const auto& [k, v] : vars->entries) {
        if (!seen.insert(k.text).second) continue;  // a duplicate key, reported already
        if (!is_identifier(k.text)) {
          error(k.loc, "invalid variable name '" + k.text + "' (letters, digits and '_', not starting with a digit)");
        } else if (Vars::is_builtin(k.text)) {
          error(k.loc, "'" + k.text + "' is a built-in variable and cannot be redefined");
        } else if (v.is_seq() || v.is_map()) {
          error(v.loc, "variable '" + k.text + "' must be a scalar (a string or a number), not " + describe(v));
        } else if (!vars_.defined(k.text) && vars_.size() >= kMaxVars) {
          error(k.loc, "more than " + std::to_string(kMaxVars) + " variables");
          break;
        } else {
          vars_.define(k.text, v);
        }
      }
    }
  }
  // --var wins over every file.
  for (const std::string& s : options_.vars) {
    const SourceLocation at{"--var " + utf8_safe(s), 0, 0};
    if (invalid_utf8_at(s) != std::string::npos) {
      error(at, "not valid UTF-8 text");
      continue;
    }
    const auto eq = s.find('=');
    const std::string name = s.substr(0, eq);
    if (eq == std::string::npos || !is_identifier(name)) {
      error(at, "expected --var NAME=VALUE");
      continue;
    }
    if (Vars::is_builtin(name)) {
      error(at, "'" + name + "' is a built-in variable and cannot be redefined");
      continue;
    }
    YNode value;
    value.kind = YNode::Kind::Scalar;
    value.text = s.substr(eq + 1);
    value.loc = at;
    (files_.empty() ? include_vars_ : vars_).define(name, value);
  }
}

void Loader::collect() {
  for (std::size_t idx : post_) {
    FileDoc& f = files_[idx];
    for (auto& [k, v] : f.root.entries)
      if (k.text != "vars" && k.text != "include") vars_.substitute_tree(v, diags_);

    if (f.main) {
      if (const YNode* p = f.root.find("pipeline"); p && !p->is_null()) {
        if (p->is_scalar())
          name_ = p->text;
        else
          error(p->loc, "'pipeline' is the pipeline's name, not " + describe(*p));
        name_loc_ = p->loc;
      }
      if (const YNode* d = f.root.find("doc"); d && !d->is_null()) {
        if (d->is_scalar())
          doc_ = d->text;
        else
          error(d->loc, "'doc' is a text, not " + describe(*d));
      }
    }
    if (const YNode* s = f.root.find("settings"); s && !s->is_null()) {
      if (!s->is_map()) {
        error(s->loc, "'settings' is a map (" + join(kSettingsKeys) + "), not " + describe(*s));
      } else {
        std::set<std::string> seen;
        for (const auto& [k, v] : s->entries) {
          if (!seen.insert(k.text).second) continue;
          if (std::find(kSettingsKeys.begin(), kSettingsKeys.end(), k.text) == kSettingsKeys.end()) {
            error(k.loc, "unknown settings key '" + k.text + "'" + did_you_mean(k.text, kSettingsKeys) +
                             "; valid keys: " + join(kSettingsKeys));
            continue;
          }
          settings_[k.text] = {k.loc, v};  // later files (the includers) win
        }
      }
    }
    collect_stanzas(f, "sources", sources_);
    collect_stanzas(f, "nodes", nodes_);
  }
  resolved_vars_ = vars_.resolve_all(diags_);
}

void Loader::collect_stanzas(const FileDoc& f, const char* section, std::vector<Stanza>& out) {
  const YNode* sec = f.root.find(section);
  if (!sec || sec->is_null()) return;
  const bool nodes = std::string(section) == "nodes";
  if (!sec->is_map()) {
    error(sec->loc, std::string("'") + section + "' is a map of name: stanza (e.g. `" +
                        (nodes ? "scaled: {type: test.scale, inputs: {x: source.value}}" : "test: {type: io.pcd}") +
                        "`), not " + describe(*sec));
    return;
  }
  for (const auto& [k, v] : sec->entries) {
    const std::string& name = k.text;  // C++17: a lambda cannot capture a structured binding
    auto first = std::find_if(out.begin(), out.end(), [&](const Stanza& s) { return s.name == name; });
    if (first != out.end()) {
      error(k.loc, std::string("duplicate ") + (nodes ? "node" : "source") + " name '" + k.text +
                       "' (first defined at " + first->loc.str() + ")");
      continue;
    }
    out.push_back(Stanza{k.text, k.loc, v});
  }
}

void Loader::apply_sets() {
  for (const std::string& s : options_.sets) {
    const SourceLocation at{"--set " + utf8_safe(s), 0, 0};
    if (invalid_utf8_at(s) != std::string::npos) {
      error(at, "not valid UTF-8 text");
      continue;
    }
    const auto eq = s.find('=');
    const auto dot = s.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq) {
      error(at, "expected --set NODE.PARAM=VALUE (NODE is a node or a source)");
      continue;
    }
    const std::string name = s.substr(0, dot), param = s.substr(dot + 1, eq - dot - 1);
    auto by_name = [&](const Stanza& st) { return st.name == name; };
    Stanza* target = nullptr;
    if (auto it = std::find_if(nodes_.begin(), nodes_.end(), by_name); it != nodes_.end())
      target = &*it;
    else if (auto it2 = std::find_if(sources_.begin(), sources_.end(), by_name); it2 != sources_.end())
      target = &*it2;
    if (!target) {
      std::vector<std::string> names;
      for (const auto& st : nodes_) names.push_back(st.name);
      for (const auto& st : sources_) names.push_back(st.name);
      error(at, "no node or source named '" + name + "'" + did_you_mean(name, names));
      continue;
    }
    YNode value;
    std::vector<Diagnostic> parse_errors;
    if (!parse_yaml(s.substr(eq + 1), at.file, -1, value, parse_errors, &yaml_budget_)) {
      error(at, "the value is not valid YAML: " + parse_errors.front().message);
      continue;
    }
    relocate(value, at, -1);
    vars_.substitute_tree(value, diags_);

    YNode& body = target->body;
    if (!body.is_map()) continue;  // reported by validation
    YNode* params = body.find("params");
    if (!params) {
      YNode key;
      key.kind = YNode::Kind::Scalar;
      key.text = "params";
      key.loc = at;
      body.entries.emplace_back(key, YNode{});
      params = &body.entries.back().second;
      params->loc = at;
    }
    if (params->is_null()) params->kind = YNode::Kind::Map;
    if (!params->is_map()) continue;  // reported by validation
    auto& e = params->entries;
    e.erase(std::remove_if(e.begin(), e.end(), [&](const auto& kv) { return kv.first.text == param; }), e.end());
    YNode key;
    key.kind = YNode::Kind::Scalar;
    key.text = param;
    key.loc = at;
    e.emplace_back(key, value);
  }
}

}  // namespace homesight::config

namespace homesight {

Graph load_graph_text(const std::string& text, const std::string& path, const Registry& registry,
                      const LoadOptions& options) {
  return config::Loader(registry, options).load(text, path);
}

Graph load_graph(const std::string& path, const Registry& registry, const LoadOptions& options) {
  std::string text;
  if (const std::string why = config::read_pipeline_file(path, text); !why.empty())
    throw ConfigErrors({Diagnostic{SourceLocation{path, 0, 0}, "cannot load pipeline '" + path + "': " + why}});
  return load_graph_text(text, path, registry, options);
}

}  // namespace homesight
