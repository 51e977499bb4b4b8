#include "score_math.h"

#include "homesight/error.h"

namespace homesight::fusion {

std::size_t LabelAxis::add(const std::string& label) {
  auto it = index_.find(label);
  if (it != index_.end()) return it->second;
  index_.emplace(label, labels_.size());
  labels_.push_back(label);
  return labels_.size() - 1;
}

long LabelAxis::find(const std::string& label) const {
  auto it = index_.find(label);
  return it == index_.end() ? -1 : long(it->second);
}

Eigen::VectorXf LabelAxis::align(const Scores& s) {
  add(s.labels);
  return align_const(s);
}

Eigen::VectorXf LabelAxis::align_const(const Scores& s) const {
  Eigen::VectorXf v = Eigen::VectorXf::Zero(Eigen::Index(labels_.size()));
  const std::size_t n = std::min(s.labels.size(), std::size_t(s.values.size()));
  for (std::size_t i = 0; i < n; ++i) {
    const long k = find(s.labels[i]);
    if (k < 0) throw internal_error("label '" + s.labels[i] + "' is not on the label axis");
    v[Eigen::Index(k)] = s.values[Eigen::Index(i)];
  }
  return v;
}

Eigen::VectorXf padded(const Eigen::VectorXf& v, std::size_t n) {
  if (std::size_t(v.size()) >= n) return v;
  Eigen::VectorXf out = Eigen::VectorXf::Zero(Eigen::Index(n));
  out.head(v.size()) = v;
  return out;
}

Decision decide(const Eigen::VectorXf& values, const std::vector<std::string>& labels, float tolerance) {
  Decision d;
  const Eigen::Index n = std::min<Eigen::Index>(values.size(), Eigen::Index(labels.size()));
  if (n == 0) return d;
  const float m = values.head(n).maxCoeff();
  if (!(m > tolerance)) return d;
  for (Eigen::Index i = 0; i < n; ++i)
    if (values[i] >= m - tolerance) d.tied.push_back(labels[std::size_t(i)]);
  d.confidence = m;
  if (d.tied.size() == 1) {
    d.kind = DecisionKind::Decided;
    d.label = d.tied.front();
  } else {
    d.kind = DecisionKind::Undecided;
    d.label = kUndecided;
  }
  return d;
}

Scores make_scores(const std::vector<std::string>& labels, const Eigen::VectorXf& values) {
  Scores s;
  s.labels = labels;
  s.values = padded(values, labels.size()).head(Eigen::Index(labels.size()));
  s.confidence = s.values.size() ? std::max(0.0f, s.values.maxCoeff()) : 0.0f;
  return s;
}

std::size_t common_size(const std::vector<const ScoresList*>& inputs, const std::string& node, const std::string& port,
                        const std::string& sample) {
  if (inputs.empty()) throw config_error("no input is connected to '" + port + "'").node(node).port(port);
  const std::size_t n = inputs.front()->size();
  for (const ScoresList* in : inputs)
    if (in->size() != n) {
      std::string sizes;
      for (std::size_t i = 0; i < inputs.size(); ++i) sizes += (i ? ", " : "") + std::to_string(inputs[i]->size());
      throw data_error("the inputs of '" + port + "' describe different numbers of segments (" + sizes +
                       "): wire classifiers of the same segmentation")
          .node(node)
          .port(port)
          .sample(sample);
    }
  return n;
}

}  // namespace homesight::fusion
