#pragma once
// `${name}` substitution: variables from `vars:` and `--var`, the built-ins ${pipeline_dir}
// and ${here}, `$${` as an escape, cycles and unknown names reported where they were written.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "config/yaml_tree.h"

namespace homesight::config {

// Bounds on variables, so that a pipeline cannot make resolution take minutes or gigabytes:
// how many may be defined (files and --var together), how deep a variable's value may refer to
// other variables (resolution recurses), and how long a substituted text may get (`b: ${a}${a}`,
// `c: ${b}${b}`, ... doubles at each step).
inline constexpr std::size_t kMaxVars = 100000;
inline constexpr std::size_t kMaxVarDepth = 100;
inline constexpr std::size_t kMaxSubstitutedBytes = std::size_t(1) << 20;

class Vars {
 public:
  // `file_dirs[i]`: absolute directory of file i (what ${here} means there); `cwd` is ${here}
  // for values from the command line.
  Vars(std::string pipeline_dir, const std::vector<std::string>* file_dirs, std::string cwd);

  // Defines (or redefines: the later definition wins) a variable. `value` must be a scalar or null.
  void define(const std::string& name, const YNode& value);
  bool defined(const std::string& name) const { return vars_.count(name) > 0; }
  std::size_t size() const { return vars_.size(); }
  static bool is_builtin(const std::string& name) { return name == "pipeline_dir" || name == "here"; }

  // Substitutes in one scalar in place. A scalar that is exactly "${x}" (quoted or not) takes
  // x's YAML type; any other substituted scalar becomes a string. Returns false on failure.
  bool substitute(YNode& scalar, std::vector<Diagnostic>& diagnostics);
  // Every scalar value below `n` (map keys are names and are left alone).
  void substitute_tree(YNode& n, std::vector<Diagnostic>& diagnostics);

  // Every defined variable's final text (reports problems in unused variables too).
  std::map<std::string, std::string> resolve_all(std::vector<Diagnostic>& diagnostics);

  // Where substitution failed ("file:line:col"): later findings there are follow-ups, not news.
  const std::set<std::string>& failed_locations() const { return failed_; }

 private:
  enum class State { Pending, Resolving, Done, Failed };
  struct Entry {
    YNode value;
    State state = State::Pending;
    std::string text;
    bool quoted = true;
  };
  struct Expansion {
    std::string text;
    bool changed = false;
    bool single = false;         // the whole text was one ${name}
    bool single_quoted = false;  // ... and that variable's value is a string
  };

  bool expand(const std::string& in, int file, const SourceLocation& at, Expansion& e,
              std::vector<Diagnostic>& diagnostics);
  bool lookup(const std::string& name, int file, const SourceLocation& at, std::string& text, bool& quoted,
              std::vector<Diagnostic>& diagnostics);
  std::string dir_of(int file) const;

  std::string pipeline_dir_;
  const std::vector<std::string>* file_dirs_;
  std::string cwd_;
  std::map<std::string, Entry> vars_;
  std::vector<std::string> resolving_;  // the chain being resolved, for cycle messages
  std::set<std::string> failed_;
};

}  // namespace homesight::config
