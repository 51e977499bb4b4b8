// The plugin's one exported symbol: its descriptor (ABI version, name, version, build tag and
// the register function the loader calls once).
#include "homesight/plugin.h"
#include "ladder.h"

namespace {
void register_all(homesight::Registry& r) {
  ladder::register_step1(r);
  ladder::register_step2(r);
  ladder::register_step3(r);
  ladder::register_step4(r);
}
}  // namespace

HOMESIGHT_PLUGIN("ladder", "1.0.0", register_all)
