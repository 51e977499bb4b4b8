#include "algorithms/label_image.h"

namespace homesight::seg {

LabelImage make_label_image(const CloudView& view, const std::vector<int>& in_range, const std::vector<int>& floor,
                            const std::vector<int>& walls, const Segments& kept, const Segments& rejected) {
  LabelImage img;
  img.width = view.width;
  img.height = view.height;
  img.labels.resize(view.size);
  for (std::size_t i = 0; i < view.size; ++i) img.labels[i] = start_label(view.valid(i), false);
  auto paint = [&](const std::vector<int>& idx, Label l) {
    for (int i : idx) img.labels[std::size_t(i)] = l;
  };
  paint(in_range, kRejected);
  paint(floor, kFloor);
  paint(walls, kWall);
  for (const auto& s : rejected) paint(s.indices, kRejected);
  for (const auto& s : kept) paint(s.indices, kObject);
  return img;
}

}  // namespace homesight::seg
