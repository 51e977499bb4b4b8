#pragma once
// The report's plots, drawn as inline SVG: precision–recall curves, a confusion heat map and a
// horizontal bar chart. Each returns one <svg class="plot" id=ID> element; all text is escaped.
#include <string>
#include <vector>

namespace homesight::report {

struct PrPoint {
  double threshold = 0, precision = 0, recall = 0;
};
struct PrSeries {
  std::string name;
  std::vector<PrPoint> points;  // thresholds decreasing (recall non-decreasing)
  bool has_area = false;
  double area = 0;  // average precision; shown in the legend
};
// Recall on x, precision on y, both [0, 1]; one coloured line with markers per series; the
// legend names each series with its area ("AP 0.812", "AP n/a" without one).
std::string pr_curve_svg(const std::vector<PrSeries>& series, const std::string& id);

struct Heatmap {
  std::vector<std::string> rows, columns;
  std::vector<std::vector<double>> counts;  // counts[row][column]
  std::string row_title = "true object", column_title = "answer";
};
// One cell per count, shaded by its share of the row (so the diagonal reads as per-class
// recall) with the count written in it; row names on the left, column names on top, and a
// colour scale from 0 to 100 % of the row.
std::string heatmap_svg(const Heatmap& h, const std::string& id);

struct Bar {
  std::string label;
  double value = 0;
  std::string note;  // written after the value ("3 calls")
};
// One horizontal bar per entry, scaled to the largest value, the value and unit at its end.
std::string bar_chart_svg(const std::vector<Bar>& bars, const std::string& unit, const std::string& id,
                          const std::string& title);

}  // namespace homesight::report
