#pragma once
// The parameters ros.bag declares, shared with `homesight ros` (the live node subscribes to the
// topics they name and converts the messages the same way).
#include "algorithms/bag/bag_source.h"
#include "homesight/contract.h"
#include "homesight/params.h"

namespace homesight::rosio {

void declare_bag_params(Contract& c);
// Config errors name the parameter (a mounting that is not 7 numbers, a zero quaternion).
BagSourceConfig bag_config(const Params& p);

}  // namespace homesight::rosio
