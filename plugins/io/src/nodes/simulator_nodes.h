#pragma once
// The io plugin's simulator part registers its nodes from these.
#include "homesight/contract.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "algorithms/simulator/kinect.h"

namespace homesight::io::sim {

void register_simulator_sources(Registry& r);  // io.simulator, io.object_library
void register_dataset_nodes(Registry& r);      // io.dataset, io.dataset_writer
void register_contact_sheet(Registry& r);      // io.contact_sheet

// The Kinect model's parameters, shared by every node that renders.
void declare_sensor_params(Contract& c);
SensorModel sensor_from_params(const Params& p);

}  // namespace homesight::io::sim
