// The eval plugin: measures, pictures and reports.
#include "homesight/plugin.h"

// One line per file of src/nodes/ (each defines homesight::eval::register_<part>).
#define EVAL_PARTS(X)  \
  X(segmentation_eval) \
  X(scene_picture)     \
  X(recognition_eval)  \
  X(truth)
HOMESIGHT_PLUGIN_PARTS(homesight::eval, register_eval, EVAL_PARTS)

HOMESIGHT_PLUGIN("eval", "0.1.0", register_eval)
