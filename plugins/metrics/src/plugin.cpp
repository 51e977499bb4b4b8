// The metrics plugin: histogram distances (thesis §2.4) as components of kind "metric".
#include "homesight/plugin.h"

// One line per file of src/nodes/ (each defines homesight::metrics::register_<part>).
#define METRICS_PARTS(X) \
  X(l2)                  \
  X(l1)                  \
  X(chi2)                \
  X(jeffreys)            \
  X(squared_chord)       \
  X(emd)                 \
  X(diffusion)  // diffusion, diffusion_sigma1, diffusion_sigma2
HOMESIGHT_PLUGIN_PARTS(homesight::metrics, register_metrics, METRICS_PARTS)

HOMESIGHT_PLUGIN("metrics", "0.1.0", register_metrics)
