// The Timing value type: how long a segmentation node took on one sample, for eval.segmentation.
#include "homesight/registry.h"
#include "homesight/serialize.h"
#include "homesight/types/timing.h"

namespace homesight::seg {

void register_timing_type(Registry& r) {
  r.type<Timing>(
      "how long a node took on one sample (node name, milliseconds)",
      [](const Timing& t) {
        return Json{{"node", t.node}, {"ms", t.ms}};
      },
      [](const Timing& t, std::ostream& os) {
        bin::write_string(os, t.node);
        bin::write(os, t.ms);
      },
      [](std::istream& is) {
        Timing t;
        t.node = bin::read_string(is);
        t.ms = bin::read<double>(is);
        return t;
      });
}

}  // namespace homesight::seg
