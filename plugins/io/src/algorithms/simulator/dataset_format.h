#pragma once
// The homesight dataset format on disk (docs/dataset-format.md): per sample an organized PCD
// (XYZRGBA, binary_compressed), a 16-bit PNG of instance ids, an 8-bit PNG of class codes and
// one line of index.jsonl; optionally a colour PNG, a 16-bit depth PNG (millimetres) and
// intrinsics.yaml.
#include <string>

#include "homesight/json.h"
#include "homesight/node.h"
#include "homesight/types/frame.h"

namespace homesight::io::dataset {

inline constexpr const char* kFormatName = "homesight-dataset";
inline constexpr int kFormatVersion = 1;
inline constexpr const char* kIndexFile = "index.jsonl";
inline constexpr const char* kDatasetFile = "dataset.json";
inline constexpr const char* kIntrinsicsFile = "intrinsics.yaml";

struct WriteOptions {
  bool rgbd = false;  // also colour PNG + depth PNG (mm)
};

// Write one sample's files under `dir` (atomically, each through a temporary file) and return
// its index.jsonl line (without the trailing newline's framing: one JSON object).
Json write_sample(const std::string& dir, const SampleInfo& info, const Frame& frame, const WriteOptions& options);

// Write `text` to `path` through a temporary file and a rename.
void write_text_atomic(const std::string& path, const std::string& text);

// intrinsics.yaml text for the RGB-D image path.
std::string intrinsics_yaml(const Intrinsics& k);

// One parsed index line, with where it came from (for error messages).
struct IndexEntry {
  Json line;
  std::string index_file;
  int line_number = 0;
};

// Read a sample listed in the index back into a Frame. Throws Error(Data) naming the file (and
// the index line that listed it) for missing or unreadable files and wrong sizes, and for a file
// that is not inside `dir` once resolved (absolute paths, "..", symlinks leading out) unless
// `allow_outside`.
Frame read_sample(const std::string& dir, const IndexEntry& entry, bool allow_outside = false);

}  // namespace homesight::io::dataset
