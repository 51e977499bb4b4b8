#pragma once
#include "homesight/registry.h"

namespace homesight::classifiers {
// Each node's file registers it.
void register_mlp(Registry& r);      // classifiers.mlp
void register_knn(Registry& r);      // classifiers.knn
void register_novelty(Registry& r);  // classifiers.novelty
void register_ground_truth(Registry& r);  // classifiers.ground_truth
}  // namespace homesight::classifiers
