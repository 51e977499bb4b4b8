#include "ground_truth.h"

#include "homesight/kernels/label_counts.h"

namespace homesight::fusion {

std::map<int, std::string> object_names(const Json& meta) {
  std::map<int, std::string> out;
  auto read = [&](const Json& list) {
    if (!list.is_array()) return;
    for (const Json& o : list)
      if (o.is_object() && o.contains("id") && o["id"].is_number_integer() && o.contains("name") &&
          o["name"].is_string())
        out[o["id"].get<int>()] = o["name"].get<std::string>();
  };
  if (meta.is_object() && meta.contains("objects")) read(meta["objects"]);
  if (meta.is_object() && meta.contains("meta") && meta["meta"].is_object() && meta["meta"].contains("objects"))
    read(meta["meta"]["objects"]);
  return out;
}

int truth_object(const Frame& f, const Segment& s, double min_fraction) {
  if (f.instance_labels.empty() || s.indices.empty()) return -1;
  int best = -1;
  std::size_t most = 0;
  for (const kernels::LabelCount& c : kernels::count_labels(f.instance_labels, s.indices).labels)
    if (c.label > 0 && c.count > most) most = c.count, best = int(c.label) - 1;  // a tie keeps the lower id
  if (best < 0 || double(most) < min_fraction * double(s.indices.size())) return -1;
  return best;
}

std::string truth_label(const Frame& f, const Segment& s, const std::map<int, std::string>& names,
                        double min_fraction) {
  const int id = truth_object(f, s, min_fraction);
  if (id < 0) return "";
  auto it = names.find(id);
  if (it != names.end()) return it->second;
  if (f.object_id == id && !f.object_label.empty()) return f.object_label;
  return "object " + std::to_string(id);
}

}  // namespace homesight::fusion
