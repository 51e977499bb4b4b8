#pragma once
// The plugin-authoring ladder (docs/plugin-authoring.md): one register function per step. The
// plugin's entry point (plugin.cpp) calls them all.
#include "homesight/registry.h"

namespace ladder {
void register_step1(homesight::Registry& r);  // ladder.hue_histogram: a stateless node
void register_step2(homesight::Registry& r);  // metric ladder_canberra: a component
void register_step3(homesight::Registry& r);  // ladder.nearest_centroid: a trainable node
void register_step4(homesight::Registry& r);  // ladder.Extents, ladder.extent, ladder.size_filter
}  // namespace ladder
