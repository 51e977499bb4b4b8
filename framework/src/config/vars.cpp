#include "config/vars.h"

#include <algorithm>

namespace homesight::config {

Vars::Vars(std::string pipeline_dir, const std::vector<std::string>* file_dirs, std::string cwd)
    : pipeline_dir_(std::move(pipeline_dir)), file_dirs_(file_dirs), cwd_(std::move(cwd)) {}

void Vars::define(const std::string& name, const YNode& value) {
  Entry e;
  e.value = value;
  vars_[name] = std::move(e);
}

std::string Vars::dir_of(int file) const {
  if (file >= 0 && file_dirs_ && static_cast<std::size_t>(file) < file_dirs_->size()) return (*file_dirs_)[file];
  return cwd_;
}

bool Vars::lookup(const std::string& name, int file, const SourceLocation& at, std::string& text, bool& quoted,
                  std::vector<Diagnostic>& diagnostics) {
  if (name == "here" || name == "pipeline_dir") {
    text = name == "here" ? dir_of(file) : pipeline_dir_;
    quoted = true;
    return true;
  }
  auto it = vars_.find(name);
  if (it == vars_.end()) {
    std::vector<std::string> names{"here", "pipeline_dir"};
    for (const auto& [n, e] : vars_) names.push_back(n);
    diagnostics.push_back({at, "unknown variable '" + name + "'" + did_you_mean(name, names) +
                                   " (define it under 'vars:' or pass --var " + name + "=VALUE)"});
    return false;
  }
  Entry& e = it->second;
  switch (e.state) {
    case State::Done:
      text = e.text;
      quoted = e.quoted;
      return true;
    case State::Failed:
      return false;  // already reported where it went wrong
    case State::Resolving: {
      auto from = std::find(resolving_.begin(), resolving_.end(), name);
      std::string chain;
      for (auto i = from; i != resolving_.end(); ++i) chain += *i + " -> ";
      diagnostics.push_back({e.value.loc, "variable cycle: " + chain + name});
      for (auto i = from; i != resolving_.end(); ++i) vars_[*i].state = State::Failed;
      return false;
    }
    case State::Pending:
      break;
  }
  if (resolving_.size() >= kMaxVarDepth) {
    diagnostics.push_back({e.value.loc, "variable '" + name + "' is nested more than " + std::to_string(kMaxVarDepth) +
                                            " variables deep (" + resolving_.front() + " -> ... -> " + name + ")"});
    for (const auto& r : resolving_) vars_[r].state = State::Failed;
    e.state = State::Failed;
    return false;
  }
  e.state = State::Resolving;
  resolving_.push_back(name);
  Expansion x;
  const YNode value = e.value;
  bool ok = value.is_null() ? true : expand(value.text, value.file, value.loc, x, diagnostics);
  resolving_.pop_back();
  Entry& done = vars_[name];
  if (!ok || done.state == State::Failed) {
    done.state = State::Failed;
    return false;
  }
  done.state = State::Done;
  if (value.is_null()) {
    done.text = "";
    done.quoted = true;
  } else {
    done.text = x.changed ? x.text : value.text;
    done.quoted = x.single ? x.single_quoted : (value.quoted || x.changed);
  }
  text = done.text;
  quoted = done.quoted;
  return true;
}

bool Vars::expand(const std::string& in, int file, const SourceLocation& at, Expansion& e,
                  std::vector<Diagnostic>& diagnostics) {
  e = Expansion{};
  const std::size_t n = in.size();
  std::size_t i = 0;
  while (i < n) {
    if (in.compare(i, 3, "$${") == 0) {
      e.text += "${";
      e.changed = true;
      i += 3;
      continue;
    }
    if (in.compare(i, 2, "${") == 0) {
      std::size_t close = in.find('}', i + 2);
      if (close == std::string::npos) {
        diagnostics.push_back({at, "unterminated '${' in \"" + in + "\" (write '$${' for a literal '${')"});
        return false;
      }
      std::string name = in.substr(i + 2, close - i - 2);
      std::string text;
      bool quoted = true;
      if (!lookup(name, file, at, text, quoted, diagnostics)) return false;
      if (i == 0 && close == n - 1) {
        e.single = true;
        e.single_quoted = quoted;
      }
      if (e.text.size() + text.size() > kMaxSubstitutedBytes) {
        diagnostics.push_back({at, "substituting ${" + name + "} makes a text longer than " +
                                       std::to_string(kMaxSubstitutedBytes >> 20) + " MiB"});
        return false;
      }
      e.text += text;
      e.changed = true;
      i = close + 1;
      continue;
    }
    e.text += in[i++];
  }
  return true;
}

bool Vars::substitute(YNode& scalar, std::vector<Diagnostic>& diagnostics) {
  if (!scalar.is_scalar() || scalar.text.find('$') == std::string::npos) return true;
  Expansion x;
  if (!expand(scalar.text, scalar.file, scalar.loc, x, diagnostics)) {
    failed_.insert(scalar.loc.str());
    return false;
  }
  if (!x.changed) return true;
  scalar.text = x.text;
  // Quoted or not: in flow maps `{count: "${n}"}` must be quoted, and should still be an int.
  scalar.quoted = x.single ? x.single_quoted : true;
  return true;
}

void Vars::substitute_tree(YNode& n, std::vector<Diagnostic>& diagnostics) {
  switch (n.kind) {
    case YNode::Kind::Scalar:
      substitute(n, diagnostics);
      return;
    case YNode::Kind::Seq:
      for (auto& item : n.items) substitute_tree(item, diagnostics);
      return;
    case YNode::Kind::Map:
      for (auto& [k, v] : n.entries) substitute_tree(v, diagnostics);
      return;
    case YNode::Kind::Null:
      return;
  }
}

std::map<std::string, std::string> Vars::resolve_all(std::vector<Diagnostic>& diagnostics) {
  std::map<std::string, std::string> out;
  std::vector<std::string> names;
  for (const auto& [name, e] : vars_) names.push_back(name);
  for (const auto& name : names) {
    std::string text;
    bool quoted = true;
    if (lookup(name, -1, vars_[name].value.loc, text, quoted, diagnostics)) out[name] = text;
  }
  return out;
}

}  // namespace homesight::config
