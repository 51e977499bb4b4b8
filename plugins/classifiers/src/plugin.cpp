// The classifiers plugin: the feed-forward network (thesis §5.4) and the nearest-neighbour
// classifier with physically guided model selection (§6.2–6.3), plus novelty detection for
// incremental learning (§7.6.2), and the training views' ground truth they learn from.
#include "homesight/plugin.h"
#include "registration.h"

namespace {
void register_classifiers(homesight::Registry& r) {
  using namespace homesight::classifiers;
  register_mlp(r);
  register_knn(r);
  register_novelty(r);
  register_ground_truth(r);
}
}  // namespace

HOMESIGHT_PLUGIN("classifiers", "0.1.0", register_classifiers)
