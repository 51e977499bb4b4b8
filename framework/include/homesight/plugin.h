#pragma once
// What a plugin shared library exports: one C-ABI descriptor. The loader reads abi_version
// first (it is the first field in every ABI), and refuses the library on a mismatch before
// calling anything in it.
#include <cstdint>

#include "homesight/registry.h"

// Bump when anything in the SDK headers changes layout or meaning.
// 2: streaming fit; 3: report shares (Node::add_to_report); 4: one fit API, the streaming one
// (Node::fit and Node::fit_streams gone, BatchLearner added).
#define HOMESIGHT_ABI_VERSION 4u

#ifndef HOMESIGHT_PLUGIN_ABI
#define HOMESIGHT_PLUGIN_ABI HOMESIGHT_ABI_VERSION
#endif

#ifndef HOMESIGHT_BUILD_TAG
#define HOMESIGHT_BUILD_TAG "gcc-" __VERSION__
#endif

extern "C" {
struct HomesightPluginDescriptor {
  std::uint32_t abi_version;
  const char* name;
  const char* version;
  const char* build_tag;
  void (*register_fn)(homesight::Registry&);
};
}

#define HOMESIGHT_PLUGIN_SYMBOL "homesight_plugin_descriptor"

// A plugin's registration list: one line per file of src/nodes/, each of which defines
// `void NS::register_<part>(homesight::Registry&)` next to what it registers. At namespace scope:
//   #define LADDER_PARTS(X) X(hue_histogram) X(canberra)
//   HOMESIGHT_PLUGIN_PARTS(ladder, register_all, LADDER_PARTS)  // declares them, defines register_all
//   HOMESIGHT_PLUGIN("ladder", "1.0.0", register_all)
#define HOMESIGHT_DECLARE_PART_(PART) void register_##PART(::homesight::Registry& r);
#define HOMESIGHT_CALL_PART_(PART) register_##PART(r);
#define HOMESIGHT_PLUGIN_PARTS(NS, FN, LIST) \
  namespace NS {                             \
  LIST(HOMESIGHT_DECLARE_PART_)              \
  }                                          \
  static void FN(::homesight::Registry& r) { \
    using namespace NS;                      \
    LIST(HOMESIGHT_CALL_PART_)               \
  }

// Use once per plugin, at namespace scope:
//   static void register_all(homesight::Registry& r) { r.node<MyNode>("my.node"); }
//   HOMESIGHT_PLUGIN("my", "1.0.0", register_all)
#define HOMESIGHT_PLUGIN(NAME, VERSION, REGISTER_FN)                                                                \
  extern "C" __attribute__((visibility("default"))) const HomesightPluginDescriptor homesight_plugin_descriptor = { \
      HOMESIGHT_PLUGIN_ABI, NAME, VERSION, HOMESIGHT_BUILD_TAG, REGISTER_FN};
