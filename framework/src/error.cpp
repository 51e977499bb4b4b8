#include "homesight/error.h"

#include <algorithm>

namespace homesight {

std::string SourceLocation::str() const {
  if (file.empty()) return "";
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(col);
}

const char* to_string(ErrorCategory c) {
  switch (c) {
    case ErrorCategory::Config:
      return "config";
    case ErrorCategory::Plugin:
      return "plugin";
    case ErrorCategory::Data:
      return "data";
    case ErrorCategory::Internal:
      return "internal";
  }
  return "internal";
}

Error::Error(ErrorCategory category, std::string message)
    : std::runtime_error(message), category_(category), message_(std::move(message)) {}

Error::~Error() = default;
ConfigErrors::~ConfigErrors() = default;

std::string Error::describe() const {
  std::string out;
  if (!location_.file.empty()) out += location_.str() + ": ";
  out += "error: ";
  if (!node_.empty()) out += "node '" + node_ + "': ";
  if (!sample_.empty()) out += "sample '" + sample_ + "': ";
  out += message_;
  return out;
}

std::string Diagnostic::str() const {
  std::string where = location.str();
  return (where.empty() ? std::string() : where + ": ") + "error: " + message;
}

static std::string join_diagnostics(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += (s.empty() ? "" : "\n") + d.str();
  return s;
}

ConfigErrors::ConfigErrors(std::vector<Diagnostic> diagnostics)
    : Error(ErrorCategory::Config, join_diagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // Optimal string alignment: a transposition of neighbours counts as one edit ("metirc").
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    std::size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  // A near miss: at most a third of the word wrong (at least one edit allowed).
  std::size_t allowed = std::max<std::size_t>(1, std::max(word.size(), best.size()) / 3);
  return best_d != std::string::npos && best_d <= allowed && best_d > 0 ? best : "";
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  std::string m = closest_match(word, candidates);
  return m.empty() ? "" : " (did you mean '" + m + "'?)";
}

}  // namespace homesight
