#pragma once
// Multi-modal fusion of one candidate's per-feature answers: majority vote (thesis §6.3.3), a tree
// of features by invariance (§7.5), weighted mean and product of real-valued scores.
#include <memory>
#include <string>
#include <vector>

#include "homesight/json.h"
#include "homesight/types/scores.h"

namespace homesight::fusion {

// Majority vote of 0/1 score vectors, thesis §6.3.3 and figure 6-4: each input votes for every
// label it scores >= vote_threshold; a label is kept when strictly more than half of the inputs
// vote for it. Result on the union of the input labels (first-appearance order): 1 for every kept
// label, 0 elsewhere (several 1s = a tie, none = unknown); confidence = the kept labels' share of
// the votes (0 when none is kept).
// vote_best: each input votes for its top-scoring label(s) instead (graded scores, e.g.
// classifiers.knn with scoring: margin, where a threshold would not say which label is the answer).
Scores majority_vote(const std::vector<const Scores*>& inputs, float vote_threshold, bool vote_best = false);

// Weighted mean sum_i w_i s_i / sum_i w_i on the union of the labels (absent labels score 0).
// `weights` empty = all 1. Confidence = the largest fused score.
Scores weighted_mean(const std::vector<const Scores*>& inputs, const std::vector<double>& weights);
// Weighted product prod_i max(s_i, epsilon)^w_i, renormalised to sum 1 (naive Bayes over
// independent classifiers); epsilon keeps one classifier's 0 from vetoing the others.
Scores weighted_product(const std::vector<const Scores*>& inputs, const std::vector<double>& weights, double epsilon);

// The hierarchical fusion of thesis §7.5 (proposed there, not built): features arranged in a tree
// by their invariances. A leaf is a feature name (one wired input); an inner node combines its
// children by a rule:
//   majority: a label is kept when strictly more than half of the children support it; its
//             support is the children's mean support (a child that does not support it adds 0);
//   confirm:  the first child answers; the others may only confirm: a label keeps the first child's
//             support scaled by (1 + number of confirming children) / (1 + number of others), and
//             labels the first child does not support stay 0 whatever the others say.
// A leaf supports (1) every label it scores >= vote_threshold. The root combines the top-level
// list by `root_rule` (majority: majority across branches). The fused Scores carry each label's
// support at the root (max = the answer; equal maxima = a tie; all 0 = unknown).
class FusionTree {
 public:
  // tree: a list of items, each a feature name or {name: ..., rule: majority|confirm, children: [...]}.
  // Errors (unknown or repeated features, bad rules, empty branches) are config errors naming `node`
  // and the parameter `tree`.
  static FusionTree parse(const Json& tree, const std::vector<std::string>& features, const std::string& root_rule,
                          const std::string& node);
  // One candidate: inputs[i] is the answer of features[i].
  Scores fuse(const std::vector<const Scores*>& inputs, float vote_threshold) const;
  // The tree as text, e.g. "majority(confirm(transformed_rgb, opponent_color), sprh)".
  std::string describe() const;
  // Features the tree does not use (they are wired but ignored; the node reports them).
  const std::vector<std::string>& unused() const { return unused_; }

  struct Item {
    std::string name;  // feature name for a leaf, branch name otherwise
    int feature = -1;  // leaf: index into the inputs
    std::string rule;  // inner: majority | confirm
    std::vector<Item> children;
  };

 private:
  Item root_;
  std::vector<std::string> unused_;
};

}  // namespace homesight::fusion
