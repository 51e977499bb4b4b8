#include "executor/progress.h"

#include <cstdio>

namespace homesight::exec {

namespace {
std::string format_duration(double seconds) {
  if (seconds < 0 || seconds > 1e7) return "--";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}
}  // namespace

ProgressBar::ProgressBar(bool enabled, std::string label, std::size_t total, double log_seconds)
    : enabled_((enabled || log_seconds > 0) && total > 0),
      log_seconds_(log_seconds),
      label_(std::move(label)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(std::size_t done) {
  done_ = done;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (log_seconds_ > 0) {
    if (done < total_ && now - last_draw_ >= std::chrono::duration<double>(log_seconds_)) {
      last_draw_ = now;
      log_line(done, false);
    }
    return;
  }
  if (drawn_ && done < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(done);
}

void ProgressBar::draw(std::size_t done) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0;
  const double eta = rate > 0 ? (total_ - done) / rate : -1;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(kWidth * done / total_);
  std::string bar(filled, '=');
  if (filled < kWidth) bar += '>' + std::string(kWidth - filled - 1, ' ');
  std::fprintf(stderr, "\r%s [%s] %zu/%zu  %.1f samples/s  ETA %s   ", label_.c_str(), bar.c_str(), done, total_, rate,
               format_duration(eta).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

// A whole line: a log keeps every one, so each says what it is about on its own.
void ProgressBar::log_line(std::size_t done, bool last) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0;
  if (last)
    std::fprintf(stderr, "homesight: %s: %zu/%zu samples in %s (%.1f samples/s)\n", label_.c_str(), done, total_,
                 format_duration(elapsed).c_str(), rate);
  else
    std::fprintf(stderr, "homesight: %s: %zu/%zu samples (%.0f %%), %.1f samples/s, ETA %s\n", label_.c_str(), done,
                 total_, 100.0 * done / total_, rate, format_duration(rate > 0 ? (total_ - done) / rate : -1).c_str());
  std::fflush(stderr);
  ++log_lines_;
}

void ProgressBar::finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  if (log_seconds_ > 0) {
    if (log_lines_ > 0) log_line(done_, true);  // a pass too short for a line stays quiet
    return;
  }
  draw(done_);
  std::fputc('\n', stderr);
}

}  // namespace homesight::exec
