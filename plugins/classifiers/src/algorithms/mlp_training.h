#pragma once
// Training one network the thesis' way (§5.4.1): a seeded random 90/10 split of the training set,
// seeded random initial weights, full-batch iRprop− one epoch at a time, stopping when the
// validation MSE has risen `patience` epochs in a row and keeping the best weights.
#include <cstdint>
#include <string>
#include <vector>

#include "mlp_network.h"
#include "rprop.h"

namespace homesight::classifiers {

struct MlpTrainSettings {
  int hidden = 50;
  int max_epochs = 1000;
  int patience = 5;
  double validation_fraction = 0.1;
  RpropSettings rprop;
  int threads = 2;  // gradient chunks run in parallel; the result does not depend on this
};

struct Split {
  std::vector<int> train, validation;  // row indices, ascending
};

// A random split stratified by label: of every label's samples, round(fraction · n) validate
// (at most n − 1, so every label is learnt). Deterministic for a seed.
Split split_fold(const std::vector<int>& labels, int classes, double validation_fraction, std::uint64_t seed);

struct MlpTrainResult {
  Mlp network;  // the best weights seen
  int epochs = 0, best_epoch = 0;
  std::string stop;                          // "validation" (early stop), "max_epochs", "converged" (no error left)
  double validation_mse = 0, train_mse = 0;  // of the kept weights
  double validation_accuracy = 0, train_accuracy = 0;
  std::vector<double> validation_curve;  // validation MSE after each epoch
  std::size_t train_count = 0, validation_count = 0;
  double ms = 0;
};

// Trains on the rows `split.train` of x (rows = standardised samples) with label indices `labels`.
MlpTrainResult train_mlp(const RowMatrix& x, const std::vector<int>& labels, int classes, const Split& split,
                         std::uint64_t init_seed, const MlpTrainSettings& settings);

// Mean over samples and outputs of (y − t)², and the fraction whose arg-max is the label.
struct Fit {
  double mse = 0, accuracy = 0;
};
Fit evaluate(const Mlp& net, const RowMatrix& x, const std::vector<int>& labels);
Fit evaluate(const Mlp& net, const RowMatrix& x, const std::vector<int>& labels, MlpWorkspace& ws);

// A well-mixed seed from a base seed and a purpose (fold k, initialisation k, ...).
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t purpose, std::uint64_t k);

}  // namespace homesight::classifiers
