// The classifiers plugin: the feed-forward network (thesis §5.4) and the nearest-neighbour
// classifier with physically guided model selection (§6.2–6.3), plus novelty detection for
// incremental learning (§7.6.2), and the training views' ground truth they learn from.
#include "homesight/plugin.h"

// One line per file of src/nodes/ (each defines homesight::classifiers::register_<part>).
#define CLASSIFIERS_PARTS(X) \
  X(mlp)                     \
  X(knn)                     \
  X(novelty)                 \
  X(ground_truth)
HOMESIGHT_PLUGIN_PARTS(homesight::classifiers, register_classifiers, CLASSIFIERS_PARTS)

HOMESIGHT_PLUGIN("classifiers", "0.1.0", register_classifiers)
