#pragma once
// What a classifier learns from one training sample: which of its segments shows the object, and
// the ground truth of that view (label, viewing angle, camera-to-object distance).
//
// The segment rule (docs/classifiers.md): in the offline set every sample shows one object.
// Parts of segments (Segment::part_of >= 0, made by segmentation.partial_views) are never the
// object's segment; the object segment's own parts are further views of the same object.
//  1. When the frame carries a per-pixel instance image and an object id, the segment with the
//     most pixels of that object is the object (no such pixel in any segment: the segmentation
//     missed it, and the sample teaches nothing).
// The rule reads the frame only through its ViewTruth (below), which classifiers.ground_truth
// caches, so a refit from cached segments and histograms renders no frame.
//  2. Otherwise the largest segment (most points).
//  3. Without segments, a sample with exactly one histogram uses it; with several it is an error
//     (connect `segments` so the rule can choose).
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "homesight/node.h"
#include "homesight/types/frame.h"
#include "homesight/types/segment.h"
#include "homesight/types/view_truth.h"

namespace homesight::classifiers {

struct TrainingView {
  std::size_t segment = 0;  // index into the sample's segments / histograms
  std::string label;
  double viewing_angle = std::numeric_limits<double>::quiet_NaN();  // radians
  // Camera to the segment's centroid (metres) when segments are known, else the frame's distance.
  double distance = std::numeric_limits<double>::quiet_NaN();
  // 0 for the object's segment; for one of its parts, a code of the cut (which side, how much
  // kept) so that only views cut alike are physical neighbours (eq. 6.2).
  int variant = 0;
};

// The ground truth of a sample for `segments` (null: the sample's facts only), as
// classifiers.ground_truth caches it: the rule below reads nothing else of the frame.
ViewTruth view_truth(const Frame& frame, const Segments* segments);

// The ground truth a classifier reads: the `truth` port's, else one made from the `frame` port
// (into `made`), else null (then the sample's metadata). Both connected is a config error: the
// frame would be rendered for nothing.
const ViewTruth* sample_truth(const ViewTruth* truth, const Frame* frame, const Segments* segments,
                              std::optional<ViewTruth>& made, const std::string& node);

// Throws Error(Data) naming `node`, the `truth` port and the sample when `truth` was made for
// other segments than `segments` (both non-null).
void check_truth_fits(const ViewTruth* truth, const Segments* segments, const std::string& node,
                      const std::string& sample);

// The view a training sample teaches, or nothing when it has no usable segment or label.
// `truth`/`segments` may be null (ports left unconnected); without truth the ground truth comes
// from the sample's metadata (object_label, viewing_angle, distance — what io.dataset passes
// along). `label_override` (non-empty) replaces the label. Throws Error(Data) naming node and
// sample for inconsistent inputs.
// `min_coverage` > 0 (samples with an instance image only): the sample teaches nothing unless its
// object's segment holds at least that share of the object's measured pixels — a view whose
// object was split into pieces or cut by the range limit is not a view of the object.
std::optional<TrainingView> training_view(const SampleInfo& sample, const ViewTruth* truth, const Segments* segments,
                                          std::size_t histogram_count, const std::string& label_override,
                                          const std::string& node, double min_coverage = 0.0);

// That view, then one per part of its segment (same label and angle; the part's own distance).
// Empty when the sample teaches nothing.
std::vector<TrainingView> training_views(const SampleInfo& sample, const ViewTruth* truth, const Segments* segments,
                                         std::size_t histogram_count, const std::string& label_override,
                                         const std::string& node, double min_coverage = 0.0);

// The same from a frame (null: none): its view_truth(), then the rule above.
std::optional<TrainingView> training_view(const SampleInfo& sample, const Frame* frame, const Segments* segments,
                                          std::size_t histogram_count, const std::string& label_override,
                                          const std::string& node, double min_coverage = 0.0);
std::vector<TrainingView> training_views(const SampleInfo& sample, const Frame* frame, const Segments* segments,
                                         std::size_t histogram_count, const std::string& label_override,
                                         const std::string& node, double min_coverage = 0.0);

// The share of the frame's measured pixels of its object (instance image, object_id) that
// `segment` holds; 1 when the frame has no instance image.
double object_coverage(const Frame& frame, const Segment& segment);

// The segment a sample's ground truth points at (rules 1–3 above), for measuring a classifier on
// labelled run samples; nullopt when there is none.
std::optional<std::size_t> object_segment(const ViewTruth* truth, const Segments* segments,
                                          std::size_t histogram_count);
std::optional<std::size_t> object_segment(const Frame* frame, const Segments* segments, std::size_t histogram_count);

// The index of `angle` among `count` equally spaced viewing angles 0, 2π/count, ... (nearest).
int angle_index(double angle, int count);

}  // namespace homesight::classifiers
