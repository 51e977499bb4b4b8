#pragma once
// What the io writers share: where to write (a `dir` parameter, or the node's artifact directory
// in the run directory when it is empty) and how many files they wrote, for report().
#include <atomic>
#include <mutex>
#include <string>

#include "algorithms/formats/files.h"
#include "homesight/json.h"
#include "homesight/node.h"

namespace homesight::io {

class OutputDir {
 public:
  void configure(const std::string& dir) { dir_ = dir; }
  // The directory to write into for this call.
  std::string resolve(const ProcessContext& ctx) {
    if (!dir_.empty()) return dir_;
    std::string d = ctx.artifact_dir();
    std::lock_guard<std::mutex> lock(mutex_);
    used_ = d;
    return d;
  }
  std::string path(const ProcessContext& ctx, const std::string& name) { return files::join(resolve(ctx), name); }
  void count(std::size_t n = 1) { written_ += n; }
  void reset() { written_ = 0; }
  std::size_t written() const { return written_; }
  Json report() const {
    std::lock_guard<std::mutex> lock(mutex_);
    Json j = Json::object();
    j["files_written"] = written_.load();
    j["dir"] = dir_.empty() ? used_ : dir_;
    return j;
  }

 private:
  std::string dir_, used_;
  std::atomic<std::size_t> written_{0};
  mutable std::mutex mutex_;
};

}  // namespace homesight::io
