// Registration of the simulator part of the io plugin: the simulated Kinect home and the
// homesight dataset format.
#include "nodes/simulator_nodes.h"

namespace homesight::io {
void register_simulator(Registry& r) {
  sim::register_simulator_sources(r);
  sim::register_dataset_nodes(r);
  sim::register_contact_sheet(r);
}
}  // namespace homesight::io
