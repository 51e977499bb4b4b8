// The fusion plugin: multi-modal votes over per-feature scores. Multi-view fusion is the multiview
// plugin and the semantic map the map plugin; both link this plugin's score algebra.
#include "homesight/plugin.h"

// One line per file of src/nodes/ (each defines homesight::fusion::register_<part>).
#define FUSION_PARTS(X)                             \
  X(majority)                                       \
  X(hierarchical)                                   \
  X(mean_product) /* fusion.mean, fusion.product */ \
  X(veto)
HOMESIGHT_PLUGIN_PARTS(homesight::fusion, register_fusion, FUSION_PARTS)

HOMESIGHT_PLUGIN("fusion", "0.1.0", register_fusion)
