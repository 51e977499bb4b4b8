#pragma once
// The classifiers plugin's building blocks, from the static library homesight_classifiers_internals
// (plugins/classifiers/CMakeLists.txt) that these tests link; node-level tests go through the
// plugin registry instead.
#include "algorithms/bounded_search.h"
#include "algorithms/flann_index.h"
#include "algorithms/mlp_model.h"
#include "algorithms/mlp_network.h"
#include "algorithms/mlp_training.h"
#include "algorithms/model_selection.h"
#include "algorithms/model_store.h"
#include "algorithms/rprop.h"
#include "algorithms/training_view.h"
