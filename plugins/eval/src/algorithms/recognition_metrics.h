#pragma once
// Recognition measures (docs/eval.md): what eval.recognition reports, as plain functions of
// hand-checkable inputs. A "view" is one evaluated candidate: its true label (from the instance
// image) and the classifier's answer (the labels of Scores::best(): several on a tie, none when
// unknown).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "homesight/json.h"
#include "homesight/types/frame.h"
#include "homesight/types/scores.h"
#include "homesight/types/segment.h"

namespace homesight::eval {

struct RecognitionView {
  std::string truth;                // the true object's label; "" = background (no object)
  std::vector<std::string> answer;  // the answered labels (best()), in label-set order
  double confidence = 0;            // the score the answer is taken with (PR curve)
};

struct RecognitionOptions {
  // Background candidates' answers count as false positives of the answered labels (precision,
  // the confusion matrix's "background" row, the PR curve). Off: only object views are evaluated.
  bool count_background = false;
};

// Every per-view measure: recall, strict_recall, ties, avg_labels, unknown, micro / macro
// precision and recall, per_label, per_object, object_recall, confusion, pr_curve, pr_area and
// the counts. `label_set`: the classifier's labels (the confusion matrix's columns start with
// them, so a label nobody answered still shows). The keys are documented in docs/eval.md.
Json recognition_measures(const std::vector<RecognitionView>& views, const std::vector<std::string>& label_set,
                          const RecognitionOptions& options = {});

// The precision–recall curve over a confidence threshold and its area (average precision).
struct PrPoint {
  double threshold = 0, precision = 0, recall = 0;
};
std::vector<PrPoint> pr_curve(const std::vector<RecognitionView>& views, bool count_background);
double pr_area(const std::vector<PrPoint>& curve);

// A map object of a multi-view run: its final label ("" unknown, "undecided" a tie) and the true
// labels of the candidates associated with it ("" = background), counted.
struct MapObjectTruth {
  std::string sequence;
  int id = -1;
  std::string label;
  std::map<std::string, std::size_t> truth_votes;
};
// correct_objects, map_objects, map_precision, true_objects, map_recall, by object (docs/eval.md).
Json map_measures(const std::vector<MapObjectTruth>& objects);

// The true object of a candidate: the majority instance of its pixels (instance k = object id
// k - 1, 0 = background; a tie goes to the lower instance). -1 = background. Throws Error(Data)
// when the frame has no instance image.
int majority_object(const Frame& frame, const Segment& segment);
// A name for an object id: the sample metadata's `objects: [{id, name}]` (also under `meta`),
// else the frame's object_label when it is that object, else "object <id>".
std::string object_name(int id, const Frame& frame, const Json& sample_meta);

}  // namespace homesight::eval
