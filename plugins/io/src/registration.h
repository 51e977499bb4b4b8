#pragma once
#include "homesight/registry.h"

namespace homesight::io {
// The simulator's nodes stay in simulator/ (simulator/simulator_nodes.cpp defines this and
// includes this header); every other io node registers itself in its src/nodes/ file.
void register_simulator(Registry& r);  // io.simulator, io.dataset, io.dataset_writer
}  // namespace homesight::io
