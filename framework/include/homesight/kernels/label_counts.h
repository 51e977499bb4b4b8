#pragma once
// How many of a segment's points carry each label of a label image (instance or class ids), the
// count behind every "the candidate's true object is the label most of its pixels carry". A
// segment's points lie mostly in runs of one label, so the counts are a short list with the
// last label's entry at hand, not a map updated once per point (that was ~0.3 ms a candidate).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace homesight::kernels {

struct LabelCount {
  std::uint16_t label = 0;
  std::size_t count = 0;
};

struct LabelCounts {
  std::vector<LabelCount> labels;  // ascending label order, labels that occur only
  std::size_t outside = 0;         // indices outside the image, which count for no label
  long long first_outside = 0;     // the first of them (when `outside` > 0)
};

// The counts of the labels found at `indices` in `image`.
template <class Index>
LabelCounts count_labels(const std::vector<std::uint16_t>& image, const std::vector<Index>& indices) {
  LabelCounts out;
  std::vector<LabelCount>& counts = out.labels;
  std::size_t at = 0;  // the entry of the label seen last (valid once counts is not empty)
  for (const Index i : indices) {
    bool inside = std::size_t(i) < image.size();
    if constexpr (std::is_signed_v<Index>) inside = inside && i >= 0;
    if (!inside) {
      if (out.outside++ == 0) out.first_outside = static_cast<long long>(i);
      continue;
    }
    const std::uint16_t label = image[std::size_t(i)];
    if (counts.empty() || counts[at].label != label) {
      at = 0;
      while (at < counts.size() && counts[at].label != label) ++at;
      if (at == counts.size()) counts.push_back({label, 0});
    }
    ++counts[at].count;
  }
  std::sort(counts.begin(), counts.end(), [](const LabelCount& a, const LabelCount& b) { return a.label < b.label; });
  return out;
}

}  // namespace homesight::kernels
