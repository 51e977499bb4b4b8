#pragma once
// Score algebra shared by the fusion nodes: label sets of several classifiers brought onto one
// axis, and the decision rule (arg-max; "undecided" on a tie; unknown when nothing scores).
#include <Eigen/Core>
#include <string>
#include <unordered_map>
#include <vector>

#include "homesight/types/scores.h"

namespace homesight::fusion {

inline constexpr const char* kUndecided = "undecided";  // MapObject::label on a tie
inline constexpr const char* kUnknown = "unknown";      // how "" (unknown) is written in files

// A label axis that grows in first-appearance order (deterministic: the order of the inputs).
class LabelAxis {
 public:
  LabelAxis() = default;
  explicit LabelAxis(const std::vector<std::string>& labels) { add(labels); }
  std::size_t add(const std::string& label);  // index of the label (appended when new)
  void add(const std::vector<std::string>& labels) {
    for (const auto& l : labels) add(l);
  }
  long find(const std::string& label) const;  // -1 when absent
  std::size_t size() const { return labels_.size(); }
  const std::vector<std::string>& labels() const { return labels_; }
  // `s` on this axis (labels the axis lacks are added first); absent labels score 0.
  Eigen::VectorXf align(const Scores& s);
  // `s` on this axis without growing it; throws when s has a label the axis lacks.
  Eigen::VectorXf align_const(const Scores& s) const;

 private:
  std::vector<std::string> labels_;
  std::unordered_map<std::string, std::size_t> index_;
};

// `v` padded with zeros to n entries (label axes only grow).
Eigen::VectorXf padded(const Eigen::VectorXf& v, std::size_t n);

enum class DecisionKind { Decided, Undecided, Unknown };
struct Decision {
  DecisionKind kind = DecisionKind::Unknown;
  std::string label;              // the winner; kUndecided on a tie; "" when unknown
  float confidence = 0.f;         // the winning score (0 when unknown)
  std::vector<std::string> tied;  // every label at the maximum (one when decided)
};
// Arg-max of `values` over `labels`; labels within `tolerance` of the maximum tie; unknown
// when the maximum is not above `tolerance`.
Decision decide(const Eigen::VectorXf& values, const std::vector<std::string>& labels, float tolerance = 1e-6f);
inline Decision decide(const Scores& s, float tolerance = 1e-6f) { return decide(s.values, s.labels, tolerance); }

// A Scores value from an axis and values (confidence = the maximum, 0 when empty).
Scores make_scores(const std::vector<std::string>& labels, const Eigen::VectorXf& values);

// Every input ScoresList must describe the same segments: returns the common size or throws a
// data error naming the node, the port and each input's size.
std::size_t common_size(const std::vector<const ScoresList*>& inputs, const std::string& node, const std::string& port,
                        const std::string& sample);

}  // namespace homesight::fusion
