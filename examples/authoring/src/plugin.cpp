// The plugin's one exported symbol: its descriptor (ABI version, name, version, build tag and
// the register function the loader calls once).
#include "homesight/plugin.h"

// The registration list: one line per file of src/nodes/, each of which defines
// ladder::register_<part> next to what it registers.
#define LADDER_PARTS(X)                                     \
  X(step1)  /* ladder.hue_histogram: a stateless node */    \
  X(step2)  /* metric ladder_canberra: a component */       \
  X(step3)  /* ladder.nearest_centroid: a trainable node */ \
  X(step4)  // ladder.Extents, ladder.extent, ladder.size_filter
HOMESIGHT_PLUGIN_PARTS(ladder, register_all, LADDER_PARTS)

HOMESIGHT_PLUGIN("ladder", "1.0.0", register_all)
