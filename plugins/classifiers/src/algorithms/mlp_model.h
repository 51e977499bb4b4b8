#pragma once
// What classifiers.mlp learns and persists: the labels, the input layout (which features, how
// many bins each), the per-input standardisation, and one or more networks (the §5.6 protocol
// trains folds × initialisations of them; their softmax outputs are averaged).
#include <iosfwd>
#include <string>
#include <vector>

#include "homesight/json.h"
#include "mlp_network.h"
#include "mlp_training.h"

namespace homesight::classifiers {

struct InputBlock {
  std::string feature;  // Histogram::feature
  int bins = 0;
};

struct TrainedNetwork {
  int fold = 0, init = 0;
  Mlp net;
  Json summary = Json::object();  // epochs, stop reason, MSEs, accuracies (for report()); persisted
  // Wall time of the training, for report() only: it is never written to the state, so a state
  // is a function of the training data, parameters and seed alone (the same bytes every time).
  double train_ms = -1;
};

struct MlpModel {
  std::vector<std::string> labels;  // output order
  std::vector<InputBlock> blocks;   // concatenation order
  Eigen::VectorXf mean, inv_std;    // standardisation of every input
  std::vector<TrainedNetwork> networks;

  int inputs() const { return static_cast<int>(mean.size()); }
  std::string layout_text() const;  // "sprh 625 + opponent_color 256"

  // Standardise raw concatenated inputs in place: (x − mean) / std, clipped to ±kClip; inputs that
  // never varied in training contribute 0.
  static constexpr float kClip = 8.0f;
  void standardise(Eigen::Ref<Eigen::VectorXf> x) const;
  void fit_standardisation(const RowMatrix& raw);  // from the training rows
  void standardise_rows(RowMatrix& x) const;

  // Averaged softmax of every network for one standardised input; per-network outputs in `each`
  // (optional).
  Eigen::VectorXf predict(const Eigen::Ref<const Eigen::VectorXf>& x,
                          std::vector<Eigen::VectorXf>* each = nullptr) const;

  // Versioned binary form. `hidden` (> 0) must match the stored networks' hidden units.
  void write(std::ostream& os) const;
  static MlpModel read(std::istream& is, int hidden, const std::string& what);

 private:
  static MlpModel read_unchecked(std::istream& is, int hidden, const std::string& what);
};

// What classifiers.mlp gathered from its training set: one row of raw (not yet standardised)
// concatenated inputs per training view, its label index, the labels and the input layout. The
// node can write it (param `export`), so that training can be measured and repeated on the
// full-scale features without rendering and describing the training set again (bench/mlp).
struct MlpTrainingSet {
  std::vector<std::string> labels;  // sorted; y indexes them
  std::vector<InputBlock> blocks;
  RowMatrix x;
  std::vector<int> y;

  void write(std::ostream& os) const;
  static MlpTrainingSet read(std::istream& is, const std::string& what);
};

// The §5.6 protocol on a training set: the standardisation from its rows, then `folds` random
// 90/10 splits × `inits` initialisations, one network each (fold-major order). The networks are
// independent, so they train side by side on `settings.threads` threads; each is the same
// whatever the thread count.
MlpModel train_mlp_model(MlpTrainingSet set, int folds, int inits, std::uint64_t seed,
                         const MlpTrainSettings& settings);

}  // namespace homesight::classifiers
