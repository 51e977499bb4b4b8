#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace homesight {

// Where something was written in a pipeline file. Lines and columns are 1-based; 0 = unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int col = 0;
  bool known() const { return line > 0; }
  std::string str() const;  // "file:line:col" (or just "file")
};

enum class ErrorCategory { Config, Plugin, Data, Internal };
const char* to_string(ErrorCategory c);

// The one exception type of homesight: it says what went wrong and where (node, port, parameter,
// sample, YAML location), so the CLI can print `file:line:col: error: ...`.
class Error : public std::runtime_error {
 public:
  Error(ErrorCategory category, std::string message);
  // Out of line on purpose: the key function puts the vtable and type_info in libhomesight, not
  // in each plugin, so an Error thrown by a plugin outlives the plugin being unloaded.
  ~Error() override;
  Error(const Error&) = default;
  Error(Error&&) = default;
  Error& operator=(const Error&) = default;
  Error& operator=(Error&&) = default;

  ErrorCategory category() const { return category_; }
  const std::string& message() const { return message_; }

  Error& node(std::string n) {
    node_ = std::move(n);
    return *this;
  }
  Error& port(std::string p) {
    port_ = std::move(p);
    return *this;
  }
  Error& param(std::string p) {
    param_ = std::move(p);
    return *this;
  }
  Error& sample(std::string s) {
    sample_ = std::move(s);
    return *this;
  }
  Error& at(SourceLocation l) {
    location_ = std::move(l);
    return *this;
  }

  const std::string& node() const { return node_; }
  const std::string& port() const { return port_; }
  const std::string& param() const { return param_; }
  const std::string& sample() const { return sample_; }
  const SourceLocation& location() const { return location_; }

  // Human form: "file:line:col: error: node 'x': message".
  std::string describe() const;

 private:
  ErrorCategory category_;
  std::string message_, node_, port_, param_, sample_;
  SourceLocation location_;
};

inline Error config_error(std::string m) { return Error(ErrorCategory::Config, std::move(m)); }
inline Error data_error(std::string m) { return Error(ErrorCategory::Data, std::move(m)); }
inline Error plugin_error(std::string m) { return Error(ErrorCategory::Plugin, std::move(m)); }
inline Error internal_error(std::string m) { return Error(ErrorCategory::Internal, std::move(m)); }

// One validation finding; validation collects all of them before reporting.
struct Diagnostic {
  SourceLocation location;
  std::string message;
  std::string str() const;  // "file:line:col: error: message"
};

// Thrown when a pipeline does not validate; carries every diagnostic found.
class ConfigErrors : public Error {
 public:
  explicit ConfigErrors(std::vector<Diagnostic> diagnostics);
  ~ConfigErrors() override;
  ConfigErrors(const ConfigErrors&) = default;
  ConfigErrors(ConfigErrors&&) = default;
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// "did you mean X?" support: the closest candidate within a small edit distance, or "".
std::size_t edit_distance(const std::string& a, const std::string& b);
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);
// " (did you mean 'x'?)" or "" — ready to append to a message.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace homesight
