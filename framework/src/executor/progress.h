#pragma once
// Progress of one pass on stderr (phase, samples done/total, rate, ETA): a bar redrawn with '\r'
// a few times a second on a terminal, or, for logs, a line every `log_seconds` and one at the end.
#include <chrono>
#include <cstddef>
#include <string>

namespace homesight::exec {

class ProgressBar {
 public:
  ProgressBar(bool enabled, std::string label, std::size_t total, double log_seconds = 0);
  ~ProgressBar();  // ends the line
  void update(std::size_t done);
  void finish();

 private:
  void draw(std::size_t done);
  void log_line(std::size_t done, bool last);

  bool enabled_;
  double log_seconds_;
  std::size_t log_lines_ = 0;
  std::string label_;
  std::size_t total_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false, finished_ = false;
  std::size_t done_ = 0;
};

}  // namespace homesight::exec
