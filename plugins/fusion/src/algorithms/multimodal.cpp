#include "multimodal.h"

#include <cmath>
#include <set>

#include "homesight/error.h"
#include "score_math.h"

namespace homesight::fusion {

namespace {
LabelAxis union_axis(const std::vector<const Scores*>& inputs) {
  LabelAxis axis;
  for (const Scores* s : inputs) axis.add(s->labels);
  return axis;
}
}  // namespace

Scores majority_vote(const std::vector<const Scores*>& inputs, float vote_threshold, bool vote_best) {
  LabelAxis axis = union_axis(inputs);
  const Eigen::Index n = Eigen::Index(axis.size());
  Eigen::VectorXf votes = Eigen::VectorXf::Zero(n);
  for (const Scores* s : inputs) {
    const Eigen::VectorXf v = axis.align_const(*s);
    const float top = v.size() ? v.maxCoeff() : 0.0f;
    if (vote_best)
      votes += ((v.array() == top) && (v.array() > 0.0f)).cast<float>().matrix();
    else
      votes += (v.array() >= vote_threshold).cast<float>().matrix();
  }
  Eigen::VectorXf kept = Eigen::VectorXf::Zero(n);
  float best = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (2.0f * votes[i] > float(inputs.size())) {
      kept[i] = 1.0f;
      best = std::max(best, votes[i]);
    }
  Scores out = make_scores(axis.labels(), kept);
  out.confidence = inputs.empty() ? 0.0f : best / float(inputs.size());
  return out;
}

Scores weighted_mean(const std::vector<const Scores*>& inputs, const std::vector<double>& weights) {
  LabelAxis axis = union_axis(inputs);
  Eigen::VectorXf sum = Eigen::VectorXf::Zero(Eigen::Index(axis.size()));
  double total = 0;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    sum += float(w) * axis.align_const(*inputs[i]);
    total += w;
  }
  if (total > 0) sum /= float(total);
  return make_scores(axis.labels(), sum);
}

Scores weighted_product(const std::vector<const Scores*>& inputs, const std::vector<double>& weights, double epsilon) {
  LabelAxis axis = union_axis(inputs);
  const Eigen::Index n = Eigen::Index(axis.size());
  // In logs, so that many small factors do not underflow.
  Eigen::VectorXd logp = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    const Eigen::VectorXf v = axis.align_const(*inputs[i]);
    for (Eigen::Index k = 0; k < n; ++k) logp[k] += w * std::log(std::max(double(v[k]), epsilon));
  }
  Eigen::VectorXf p = Eigen::VectorXf::Zero(n);
  if (n > 0) {
    const double m = logp.maxCoeff();
    double z = 0;
    for (Eigen::Index k = 0; k < n; ++k) z += std::exp(logp[k] - m);
    for (Eigen::Index k = 0; k < n; ++k) p[k] = float(std::exp(logp[k] - m) / z);
  }
  // Every input said "nothing" (all scores at or below epsilon): unknown, not uniform.
  bool any = false;
  for (const Scores* s : inputs)
    for (Eigen::Index k = 0; k < s->values.size(); ++k) any = any || double(s->values[k]) > epsilon;
  if (!any) p.setZero();
  return make_scores(axis.labels(), p);
}

// ---------------------------------------------------------------------------------------------

namespace {

Error tree_error(const std::string& node, const std::string& msg) {
  return config_error("parameter 'tree': " + msg).node(node).param("tree");
}

FusionTree::Item parse_item(const Json& j, const std::vector<std::string>& features, std::set<int>& used,
                            const std::string& node, const std::string& where);

std::vector<FusionTree::Item> parse_children(const Json& list, const std::vector<std::string>& features,
                                             std::set<int>& used, const std::string& node, const std::string& where) {
  if (!list.is_array() || list.empty()) throw tree_error(node, where + " must be a non-empty list");
  std::vector<FusionTree::Item> out;
  for (std::size_t i = 0; i < list.size(); ++i)
    out.push_back(parse_item(list[i], features, used, node, where + "[" + std::to_string(i) + "]"));
  return out;
}

FusionTree::Item parse_item(const Json& j, const std::vector<std::string>& features, std::set<int>& used,
                            const std::string& node, const std::string& where) {
  FusionTree::Item it;
  if (j.is_string()) {
    it.name = j.get<std::string>();
    for (std::size_t k = 0; k < features.size(); ++k)
      if (features[k] == it.name) it.feature = int(k);
    if (it.feature < 0)
      throw tree_error(node, where + ": '" + it.name + "' is not one of the wired features (parameter 'features': " +
                                 Json(features).dump() + ")" + did_you_mean(it.name, features));
    if (!used.insert(it.feature).second) throw tree_error(node, where + ": feature '" + it.name + "' is used twice");
    return it;
  }
  if (!j.is_object()) throw tree_error(node, where + " must be a feature name or a map {name, rule, children}");
  for (const auto& [k, v] : j.items()) {
    (void)v;
    if (k != "name" && k != "rule" && k != "children")
      throw tree_error(node, where + ": unknown key '" + k + "'" + did_you_mean(k, {"name", "rule", "children"}) +
                                 "; valid keys: name, rule, children");
  }
  it.name = j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>() : "";
  it.rule = j.contains("rule") ? (j["rule"].is_string() ? j["rule"].get<std::string>() : "?") : "majority";
  if (it.rule != "majority" && it.rule != "confirm")
    throw tree_error(node, where + ": rule must be majority or confirm, got " + j["rule"].dump() +
                               did_you_mean(it.rule, {"majority", "confirm"}));
  if (!j.contains("children")) throw tree_error(node, where + ": a branch needs 'children'");
  it.children = parse_children(j["children"], features, used, node,
                               where + (it.name.empty() ? "" : " (" + it.name + ")") + ".children");
  if (it.rule == "confirm" && it.children.size() < 2)
    throw tree_error(node, where + ": a confirm branch needs the answering child and at least one confirming child");
  return it;
}

Eigen::VectorXf evaluate(const FusionTree::Item& it, const std::vector<Eigen::VectorXf>& votes) {
  if (it.feature >= 0) return votes[std::size_t(it.feature)];
  std::vector<Eigen::VectorXf> c;
  for (const auto& ch : it.children) c.push_back(evaluate(ch, votes));
  const Eigen::Index n = c.front().size();
  Eigen::VectorXf out = Eigen::VectorXf::Zero(n);
  if (it.rule == "confirm") {
    const float others = float(c.size() - 1);
    for (Eigen::Index k = 0; k < n; ++k) {
      if (!(c[0][k] > 0)) continue;
      float confirming = 0;
      for (std::size_t i = 1; i < c.size(); ++i) confirming += c[i][k] > 0 ? 1.0f : 0.0f;
      out[k] = c[0][k] * (1.0f + confirming) / (1.0f + others);
    }
    return out;
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    float supporting = 0, sum = 0;
    for (const auto& v : c) {
      supporting += v[k] > 0 ? 1.0f : 0.0f;
      sum += v[k];
    }
    if (2.0f * supporting > float(c.size())) out[k] = sum / float(c.size());
  }
  return out;
}

std::string describe_item(const FusionTree::Item& it) {
  if (it.feature >= 0) return it.name;
  std::string s = it.rule + "(";
  for (std::size_t i = 0; i < it.children.size(); ++i) s += (i ? ", " : "") + describe_item(it.children[i]);
  return s + ")";
}

}  // namespace

FusionTree FusionTree::parse(const Json& tree, const std::vector<std::string>& features, const std::string& root_rule,
                             const std::string& node) {
  std::set<std::string> names;
  for (const auto& f : features)
    if (!names.insert(f).second)
      throw config_error("parameter 'features': '" + f + "' is named twice").node(node).param("features");
  if (features.empty())
    throw config_error("parameter 'features' must name each wired scores input, in wiring order")
        .node(node)
        .param("features");
  FusionTree t;
  std::set<int> used;
  t.root_.name = "root";
  t.root_.rule = root_rule;
  t.root_.children = parse_children(tree, features, used, node, "tree");
  if (root_rule == "confirm" && t.root_.children.size() < 2)
    throw tree_error(node, "a confirm root needs the answering branch and at least one confirming branch");
  for (std::size_t k = 0; k < features.size(); ++k)
    if (!used.count(int(k))) t.unused_.push_back(features[k]);
  return t;
}

Scores FusionTree::fuse(const std::vector<const Scores*>& inputs, float vote_threshold) const {
  LabelAxis axis = union_axis(inputs);
  std::vector<Eigen::VectorXf> votes;
  for (const Scores* s : inputs)
    votes.push_back((axis.align_const(*s).array() >= vote_threshold).cast<float>().matrix());
  return make_scores(axis.labels(), evaluate(root_, votes));
}

std::string FusionTree::describe() const { return describe_item(root_); }

}  // namespace homesight::fusion
