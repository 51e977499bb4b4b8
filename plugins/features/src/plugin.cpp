// The features plugin: global histograms per object candidate (shape, colour, texture) and the
// histogram spreading schemes they share.
#include "homesight/plugin.h"

// One line per file of src/nodes/ (each defines homesight::features::register_<part>).
#define FEATURES_PARTS(X)                               \
  X(spreading) /* spreading components: none, linear */ \
  X(sprh)                                               \
  X(opponent_color)                                     \
  X(transformed_rgb)                                    \
  X(hue_saturation)                                     \
  X(sift_bow)                                           \
  X(vfh)                                                \
  X(esf)
HOMESIGHT_PLUGIN_PARTS(homesight::features, register_features, FEATURES_PARTS)

HOMESIGHT_PLUGIN("features", "0.1.0", register_features)
