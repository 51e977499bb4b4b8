#pragma once
// Pixel-wise micro precision and recall of a segmentation against ground truth (thesis §4.4,
// Table 4.2's layout), accumulated over a dataset.
#include <array>
#include <cstdint>
#include <vector>

#include "homesight/json.h"
#include "homesight/types/frame.h"
#include "homesight/types/geometry.h"

namespace homesight::eval {

// The label codes the segmentation nodes paint (plugins/segmentation/src/algorithms/labels.h).
enum SegLabel : std::uint8_t {
  kSegInvalid = 0,
  kSegFloor = 1,
  kSegWall = 2,
  kSegObject = 3,
  kSegRejected = 4,
  kSegTooFar = 5
};

struct ClassCounts {
  std::uint64_t truth = 0, predicted = 0, hit = 0;
  void add(const ClassCounts& o) { truth += o.truth, predicted += o.predicted, hit += o.hit; }
};

// Counts for floor, wall, object ([0], [1], [2]) under one measure.
struct MeasureCounts {
  std::array<ClassCounts, 3> cls;
  std::uint64_t pixels = 0;  // pixels taking part
  void add(const MeasureCounts& o) {
    for (int c = 0; c < 3; ++c) cls[c].add(o.cls[c]);
    pixels += o.pixels;
  }
};

// Both measures of segmentation quality (docs/segmentation.md, "Evaluation"): strict — every
// measured pixel, only kept candidates (code 3) count as object; in range — pixels whose point
// lies beyond `max_distance` (the distance filter) are left out, and every candidate, kept or
// rejected (codes 3, 4), counts as object, since the rejection rules (size, border) drop objects
// on purpose, not by mistake.
struct FrameCounts {
  MeasureCounts strict, in_range;
  // Measured pixels by true class (PixelClass 0-4) and painted code (SegLabel 0-5), so a reader
  // sees where each class's misses went (e.g. object pixels taken by the floor margin).
  std::array<std::array<std::uint64_t, 6>, 5> confusion{};
  void add(const FrameCounts& o) {
    strict.add(o.strict), in_range.add(o.in_range);
    for (std::size_t t = 0; t < confusion.size(); ++t)
      for (std::size_t c = 0; c < confusion[t].size(); ++c) confusion[t][c] += o.confusion[t][c];
  }
};

// Pixels without a measurement (NaN) take part in neither measure. Throws Error(Data) when the
// frame has no ground truth or the sizes disagree.
FrameCounts count_frame(const Frame& frame, const LabelImage& labels, double max_distance);

// {"floor": p, "wall": p, "object": p} with null where undefined (nothing predicted / no truth).
Json precision_json(const MeasureCounts& m);
Json recall_json(const MeasureCounts& m);
// {"floor": {"invalid": n, "floor": n, ...}, ...}: rows are true classes, keys painted codes.
Json confusion_json(const FrameCounts& c);

}  // namespace homesight::eval
