#pragma once
// The nearest-neighbour classifier's models: for every object, the examples model selection kept
// (their histograms, thresholds, and where they came from). Persisted two ways:
//  - as node state (save_state/load_state): one versioned binary stream;
//  - as a model store directory (docs/classifiers.md): manifest.json (feature, layout, metric,
//    parameters, labels, per-model threshold and source sample id) and one binary file of model
//    histograms per object, objects/NNNN.bin — so adding an object (§7.6.2) writes one new file
//    and the manifest, and leaves every other object's file byte-identical.
#include <iosfwd>
#include <string>
#include <vector>

#include "homesight/json.h"
#include "mlp_network.h"  // RowMatrix

namespace homesight::classifiers {

struct StoredModel {
  std::string sample;  // the training sample it came from
  float threshold = 0.0f;
  int angle = -1;
  double distance = 0.0;
  int covered = 0;  // examples it made redundant
};

struct StoredObject {
  std::string label;
  std::size_t examples = 0;  // training views the selection saw
  std::vector<StoredModel> models;
  RowMatrix histograms;  // one row per model
};

struct ModelStore {
  std::string feature;
  // How the histograms were made: {"type": node type, "params": its resolved parameters}, or
  // null when the node was not told (classifiers.knn's feature_source parameter).
  Json feature_source = nullptr;
  std::vector<int> layout;
  std::string metric;
  double physical_threshold = 0.10;
  int viewing_angles = 6;
  std::vector<StoredObject> objects;  // in learning order; their labels are the output labels

  std::vector<std::string> labels() const;
  std::size_t model_count() const;
  int bins() const;  // product of the layout (0 before anything is learnt)
  const StoredObject* find(const std::string& label) const;

  Json manifest() const;
  static std::string object_file(std::size_t index);  // "objects/0003.bin"

  void write_state(std::ostream& os) const;
  static ModelStore read_state(std::istream& is, const std::string& what);

  // Writes (atomically, file by file, the manifest last) what differs from what `dir` holds.
  void write_directory(const std::string& dir) const;
  static ModelStore read_directory(const std::string& dir);

 private:
  static ModelStore read_state_unchecked(std::istream& is, const std::string& what);
};

}  // namespace homesight::classifiers
