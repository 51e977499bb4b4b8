// The multiview plugin: multi-view fusion by position and by sector (thesis §5.5, §6.3.4).
#include "homesight/plugin.h"

// One line per file of src/nodes/ (each defines homesight::fusion::register_<part>).
#define MULTIVIEW_PARTS(X) X(multiview)  // multiview.position, multiview.sectors (+ the ViewDecisions type)
HOMESIGHT_PLUGIN_PARTS(homesight::fusion, register_multiview_plugin, MULTIVIEW_PARTS)

HOMESIGHT_PLUGIN("multiview", "0.1.0", register_multiview_plugin)
