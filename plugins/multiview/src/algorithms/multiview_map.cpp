#include "multiview_map.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "view_decision.h"

namespace homesight::fusion {

namespace {
constexpr double kTwoPi = 6.283185307179586;

Json vec3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }
Json scores_json(const Eigen::VectorXf& v, const std::vector<std::string>& labels) {
  Json o = Json::object();
  for (std::size_t i = 0; i < labels.size(); ++i)
    o[labels[i]] = i < std::size_t(v.size()) ? double(v[Eigen::Index(i)]) : 0.0;
  return o;
}
double ratio(std::size_t a, std::size_t b) { return b ? double(a) / double(b) : 0.0; }
// sum += w · scores, where scores may be shorter than sum (labels added since: zeros), in place:
// the same sums as adding the zero-padded copy, without allocating one per view.
void add_weighted(Eigen::VectorXf& sum, const Eigen::VectorXf& scores, float w) {
  const Eigen::Index m = std::min(sum.size(), scores.size());
  sum.head(m) += w * scores.head(m);
}
}  // namespace

Json to_json(const ViewDecision& d) {
  return Json{{"segment", d.segment},         {"object", d.object},
              {"sector", d.sector},           {"label", d.label},
              {"confidence", d.confidence},   {"view_label", d.view_label},
              {"position", vec3(d.position)}, {"points", d.point_count}};
}

int MultiviewMap::sector_of(const Eigen::Vector3d& robot, const Eigen::Vector3d& object, int count) {
  double a = std::atan2(robot.y() - object.y(), robot.x() - object.x());
  if (a < 0) a += kTwoPi;
  int s = int(std::floor(a / (kTwoPi / double(count))));
  return std::min(std::max(s, 0), count - 1);
}

double MultiviewMap::distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  return config_.planar ? (a - b).head<2>().norm() : (a - b).norm();
}

std::vector<MultiviewMap::Added> MultiviewMap::add_frame(const Eigen::Vector3d& robot,
                                                         const std::vector<ViewInput>& in) {
  ++frames_;
  std::vector<Added> out(in.size());
  std::vector<std::size_t> view_ids(in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    View v;
    v.position = in[k].position;
    v.robot = robot;
    v.points = in[k].points;
    const std::size_t labels_before = axis_.size();
    v.scores = axis_.align(in[k].scores);
    if (axis_.size() != labels_before) fused_.clear();  // every object's scores gain the new labels
    v.truth = in[k].truth;
    out[k].view_decision = decide(v.scores, axis_.labels());
    v.own_label = map_label(out[k].view_decision);
    // §5.5: the nearest map object within the association radius, else a new object.
    long best = -1;
    double best_d = 0;
    for (std::size_t o = 0; o < objects_.size(); ++o) {
      const double d = distance(objects_[o].position, v.position);
      if (d <= config_.association_radius && (best < 0 || d < best_d)) {
        best = long(o);
        best_d = d;
      }
    }
    if (best < 0) {
      Object obj;
      obj.id = int(objects_.size());
      obj.position = v.position;
      objects_.push_back(obj);
      best = long(objects_.size() - 1);
    }
    Object& obj = objects_[std::size_t(best)];
    if (std::size_t(best) < fused_.size()) fused_[std::size_t(best)].reset();
    // The object's position: the mean of its views' centroids, weighted by their point counts.
    const double w = double(std::max<std::size_t>(v.points, 1));
    obj.position = (obj.position * obj.weight + v.position * w) / (obj.weight + w);
    obj.weight += w;
    v.object = obj.id;
    view_ids[k] = views_.size();
    obj.views.push_back(views_.size());
    views_.push_back(std::move(v));
    out[k].object = obj.id;
  }
  // Each candidate's decision is its object's state after the whole frame.
  std::map<int, FusedObject> touched;
  for (std::size_t k = 0; k < in.size(); ++k) {
    auto it = touched.find(out[k].object);
    if (it == touched.end()) it = touched.emplace(out[k].object, fused(std::size_t(out[k].object))).first;
    out[k].object_decision = it->second.decision;
    if (config_.sectors) out[k].sector = sector_of(robot, it->second.position, config_.sector_count);
    views_[view_ids[k]].online_label = map_label(it->second.decision);
  }
  return out;
}

FusedObject MultiviewMap::fused(std::size_t index) const {
  // An object's fusion changes only when a frame adds a view to it (its views, its position) or a
  // label to the axis (add_frame forgets it then); the others are answered from the last time.
  if (index < fused_.size() && fused_[index]) return *fused_[index];
  FusedObject f = fuse(index);
  if (fused_.size() < objects_.size()) fused_.resize(objects_.size());
  fused_[index] = f;
  return f;
}

FusedObject MultiviewMap::fuse(std::size_t index) const {
  const Object& obj = objects_.at(index);
  const Eigen::Index n = Eigen::Index(axis_.size());
  FusedObject f;
  f.id = obj.id;
  f.position = obj.position;
  f.views = obj.views.size();
  f.scores = Eigen::VectorXf::Zero(n);
  std::size_t most = 0;
  for (std::size_t vi : obj.views)
    if (views_[vi].points > most || most == 0) {
      most = views_[vi].points;
      f.best_view = vi;
    }
  if (!config_.sectors) {
    // §5.5: the views' scores averaged, weighted by their point counts.
    double total = 0;
    for (std::size_t vi : obj.views) {
      const View& v = views_[vi];
      const double w = double(std::max<std::size_t>(v.points, 1));
      add_weighted(f.scores, v.scores, float(w));
      total += w;
    }
    if (total > 0) f.scores /= float(total);
  } else {
    // §6.3.4, figure 6-5: sectors around the object by the robot's position; views averaged
    // within their sector (weighted by point count); the object's scores the mean over the
    // non-empty sectors, so many views from one place count as one opinion.
    const int s_count = config_.sector_count;
    f.sector_scores.assign(std::size_t(s_count), Eigen::VectorXf::Zero(n));
    f.sector_views.assign(std::size_t(s_count), 0);
    std::vector<double> weight(std::size_t(s_count), 0.0);
    for (std::size_t vi : obj.views) {
      const View& v = views_[vi];
      const std::size_t s = std::size_t(sector_of(v.robot, obj.position, s_count));
      const double w = double(std::max<std::size_t>(v.points, 1));
      add_weighted(f.sector_scores[s], v.scores, float(w));
      weight[s] += w;
      ++f.sector_views[s];
    }
    int seen = 0;
    for (int s = 0; s < s_count; ++s)
      if (f.sector_views[std::size_t(s)]) {
        f.sector_scores[std::size_t(s)] /= float(weight[std::size_t(s)]);
        f.scores += f.sector_scores[std::size_t(s)];
        ++seen;
      }
    if (seen) f.scores /= float(seen);
  }
  f.decision = decide(f.scores, axis_.labels());
  // One view alone may be a segmentation artefact or a piece of background: an object is
  // labelled once it has been seen min_views times.
  if (f.views < config_.min_views) f.decision = Decision{};
  return f;
}

std::vector<FusedObject> MultiviewMap::objects() const {
  std::vector<FusedObject> out;
  for (std::size_t i = 0; i < objects_.size(); ++i) out.push_back(fused(i));
  return out;
}

SemanticMap MultiviewMap::to_semantic_map(const std::string& sequence) const {
  SemanticMap m;
  m.sequence = sequence;
  for (const FusedObject& f : objects()) {
    MapObject o;
    o.id = f.id;
    o.label = map_label(f.decision);
    o.position = f.position;
    o.views = f.views;
    o.scores = make_scores(axis_.labels(), f.scores);
    o.sector_views = f.sector_views;
    m.objects.push_back(std::move(o));
  }
  return m;
}

void MultiviewMap::Recall::add(const Recall& o) {
  views += o.views, single += o.single, multi += o.multi, online += o.online;
  objects += o.objects, objects_correct += o.objects_correct;
}

Json MultiviewMap::Recall::json() const {
  return Json{{"views", views},
              {"single_view", ratio(single, views)},
              {"multi_view", ratio(multi, views)},
              {"multi_view_online", ratio(online, views)},
              {"objects", objects},
              {"object_recall", ratio(objects_correct, objects)}};
}

MultiviewMap::Recall MultiviewMap::recall() const {
  Recall r;
  const std::vector<FusedObject> objs = objects();
  // views of each true object per map object, to find the map object that holds most of them
  std::map<std::string, std::map<int, std::size_t>> held;
  for (const View& v : views_) {
    if (v.truth.empty()) continue;
    ++r.views;
    r.single += v.own_label == v.truth;
    r.multi += map_label(objs[std::size_t(v.object)].decision) == v.truth;
    r.online += v.online_label == v.truth;
    ++held[v.truth][v.object];
  }
  for (const auto& [truth, by_object] : held) {
    int best = -1;
    std::size_t most = 0;
    for (const auto& [id, count] : by_object)
      if (count > most) most = count, best = id;
    ++r.objects;
    r.objects_correct += best >= 0 && map_label(objs[std::size_t(best)].decision) == truth;
  }
  return r;
}

Json MultiviewMap::report() const {
  Json objs = Json::array();
  for (const FusedObject& f : objects()) {
    Json o{{"id", f.id},
           {"label", label_text(map_label(f.decision))},
           {"confidence", f.decision.confidence},
           {"position", vec3(f.position)},
           {"views", f.views},
           {"scores", scores_json(f.scores, axis_.labels())}};
    if (f.decision.kind == DecisionKind::Undecided) o["tied"] = f.decision.tied;
    if (config_.sectors) {
      Json sectors = Json::array();
      for (std::size_t s = 0; s < f.sector_views.size(); ++s)
        if (f.sector_views[s])
          sectors.push_back({{"sector", s},
                             {"views", f.sector_views[s]},
                             {"scores", scores_json(f.sector_scores[s], axis_.labels())}});
      o["sectors"] = std::move(sectors);
    }
    objs.push_back(std::move(o));
  }
  Json j{{"frames", frames_}, {"views", views_.size()}, {"objects", std::move(objs)}};
  const Recall r = recall();
  if (r.views) j["recall"] = r.json();
  return j;
}

}  // namespace homesight::fusion
