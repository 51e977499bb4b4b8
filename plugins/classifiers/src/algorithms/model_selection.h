#pragma once
// Physically guided model selection for the nearest-neighbour classifier (thesis §6.3.2).
//
// Algorithm 3 (neighbourhoods): the physical neighbours of an example are the other examples of
// the same object and viewing angle whose camera-to-object distance differs by at most the
// physical threshold; the example's feature-space threshold is its largest feature distance to a
// physical neighbour (eq. 6.2), and its feature neighbourhood is every other example of the same
// object — at any angle — within that threshold (eq. 6.3).
//
// Algorithm 4 (greedy cover): repeatedly keep the example with the most not-yet-covered
// neighbours (ties: the smallest neighbourhood variance, then the earliest example), mark its
// neighbours redundant, and stop when the best pick would cover ≤ 1 example. Every object keeps
// at least one model.
#include <string>
#include <vector>

#include "homesight/components/metric.h"
#include "mlp_network.h"  // RowMatrix

namespace homesight::classifiers {

// One training example's physical facts (the feature histogram is a row of a matrix).
struct ExampleFacts {
  int angle = -1;         // viewing-angle index
  double distance = 0.0;  // camera to object, metres
  int variant = 0;        // 0: a whole view; else how a part was cut (TrainingView::variant)
};

struct Neighbourhoods {
  std::vector<float> threshold;              // eq. 6.2, per example (0 without physical neighbours)
  std::vector<std::vector<int>> neighbours;  // eq. 6.3, per example, ascending, never itself
  std::vector<float> variance;               // of the feature distances to those neighbours
};

// d(query = row j, model = row i) for every pair, as the search will compare them (row j of the
// result holds the distances from example j to every example).
RowMatrix pairwise_distances(const RowMatrix& histograms, const DistanceMetric& metric);

// Algorithm 3 over the examples of ONE object (rows of `distances` = pairwise_distances()).
Neighbourhoods neighbourhoods(const RowMatrix& distances, const std::vector<ExampleFacts>& facts,
                              double physical_threshold);

// Algorithm 4: the examples kept as models, in the order they were picked.
std::vector<int> greedy_cover(const Neighbourhoods& n);

// Algorithms 3 and 4 for one object.
struct ObjectSelection {
  std::vector<int> models;        // example indices, in pick order
  std::vector<float> thresholds;  // each model's threshold
  std::vector<int> covered;       // how many examples each model made redundant
  std::size_t examples = 0;
};
ObjectSelection select_models(const RowMatrix& histograms, const std::vector<ExampleFacts>& facts,
                              const DistanceMetric& metric, double physical_threshold);
// Every example a model, each with its eq. 6.2 threshold (no greedy cover): what a nearest-
// neighbour decision over all training views needs.
ObjectSelection keep_all_models(const RowMatrix& histograms, const std::vector<ExampleFacts>& facts,
                                const DistanceMetric& metric, double physical_threshold);

// Exclusive thresholds (an extension of eq. 6.2): a model's threshold is at most `fraction` of
// its distance to the nearest view of another object, so no model admits another object's
// training view. Eq. 6.2 takes the largest distance to a physical neighbour, and one cropped or
// truncated neighbour makes it wide enough to admit most objects (then every query ties).
// `others` holds the other objects' views (rows); returns the capped thresholds.
std::vector<float> exclusive_thresholds(const RowMatrix& models, const std::vector<float>& thresholds,
                                        const RowMatrix& others, const DistanceMetric& metric, double fraction);

}  // namespace homesight::classifiers
