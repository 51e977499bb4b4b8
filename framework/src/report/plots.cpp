// Precision–recall curves, confusion heat maps and bar charts as inline SVG (plots.h).
#include "plots.h"

#include <algorithm>
#include <cmath>

#include "html.h"
#include "svg.h"

namespace homesight::report {

using svg::num;

std::string pr_curve_svg(const std::vector<PrSeries>& series, const std::string& id) {
  const double left = 58, top = 16, plot_w = 440, plot_h = 320, bottom_axis = 44;
  double legend_w = 0;
  std::vector<std::string> legend;
  for (const auto& s : series) {
    legend.push_back(s.name + "  (AP " + (s.has_area ? format_number(s.area) : std::string("n/a")) + ")");
    legend_w = std::max(legend_w, svg::text_width(legend.back(), 12));
  }
  const double legend_x = left + plot_w + 24;
  const double width = legend_x + 22 + legend_w + 10;
  const double height = std::max(top + plot_h + bottom_axis, top + 24.0 * double(series.size()) + 10);
  std::string out = svg::open(id, width, height, "precision-recall curves");
  auto X = [&](double r) { return left + std::clamp(r, 0.0, 1.0) * plot_w; };
  auto Y = [&](double p) { return top + (1 - std::clamp(p, 0.0, 1.0)) * plot_h; };
  // grid and ticks
  for (int k = 0; k <= 5; ++k) {
    const double v = k / 5.0;
    out += "<line x1=\"" + num(X(v)) + "\" y1=\"" + num(top) + "\" x2=\"" + num(X(v)) + "\" y2=\"" + num(top + plot_h) +
           "\" stroke=\"#e4e4e4\"/>";
    out += "<line x1=\"" + num(left) + "\" y1=\"" + num(Y(v)) + "\" x2=\"" + num(left + plot_w) + "\" y2=\"" +
           num(Y(v)) + "\" stroke=\"#e4e4e4\"/>";
    out += svg::text(X(v), top + plot_h + 16, format_number(v), 11, "middle");
    out += svg::text(left - 6, Y(v) + 4, format_number(v), 11, "end");
  }
  out += "<rect class=\"axes\" x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(plot_w) + "\" height=\"" +
         num(plot_h) + "\" fill=\"none\" stroke=\"#333\"/>\n";
  out += svg::text(left + plot_w / 2, top + plot_h + 36, "recall", 12, "middle");
  out += svg::text(16, top + plot_h / 2, "precision", 12, "middle",
                   "transform=\"rotate(-90 16 " + num(top + plot_h / 2) + ")\"");
  out += "\n";
  for (std::size_t k = 0; k < series.size(); ++k) {
    const auto& s = series[k];
    const std::string colour = svg::series_colour(k);
    out += "<g class=\"series\" stroke=\"" + colour + "\" fill=\"" + colour + "\">";
    if (s.points.size() > 1) {
      out += "<polyline fill=\"none\" stroke-width=\"2\" points=\"";
      for (const auto& p : s.points) out += num(X(p.recall)) + "," + num(Y(p.precision)) + " ";
      out += "\"/>";
    }
    // a marker per point (with its threshold as a tooltip), unless there are too many to see
    const std::size_t step = s.points.size() > 150 ? (s.points.size() + 149) / 150 : 1;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      if (i % step != 0 && i + 1 != s.points.size()) continue;
      const PrPoint& p = s.points[i];
      out += "<circle cx=\"" + num(X(p.recall)) + "\" cy=\"" + num(Y(p.precision)) + "\" r=\"3.5\"><title>" +
             escape(s.name) + ": threshold " + format_number(p.threshold) + ", precision " +
             format_number(p.precision) + ", recall " + format_number(p.recall) + "</title></circle>";
    }
    out += "</g>\n";
    const double ly = top + 8 + 24.0 * double(k);
    out +=
        "<rect x=\"" + num(legend_x) + "\" y=\"" + num(ly) + "\" width=\"14\" height=\"14\" fill=\"" + colour + "\"/>";
    out += svg::text(legend_x + 20, ly + 12, legend[k], 12, "start", "class=\"legend\"") + "\n";
  }
  if (series.empty()) out += svg::text(left + plot_w / 2, top + plot_h / 2, "no curve", 14, "middle");
  return out + svg::close();
}

std::string heatmap_svg(const Heatmap& h, const std::string& id) {
  const std::size_t nr = h.rows.size(), nc = h.columns.size();
  double row_label_w = 0, col_label_w = 0;
  for (const auto& r : h.rows) row_label_w = std::max(row_label_w, svg::text_width(r, 12));
  for (const auto& c : h.columns) col_label_w = std::max(col_label_w, svg::text_width(c, 12));
  double max_count = 0;
  for (const auto& r : h.counts)
    for (double v : r) max_count = std::max(max_count, v);
  const double cell = std::clamp(640.0 / double(std::max<std::size_t>(nc, 1)), 22.0, 48.0);
  const double font = cell < 30 ? 9 : 11;
  const double left = 24 + row_label_w + 8;
  const double top = 22 + col_label_w * 0.72 + 10;  // column labels at -45°
  const double grid_w = cell * double(nc), grid_h = cell * double(nr);
  const double scale_x = left + grid_w + 28;
  const double width = std::max(scale_x + 70, left + grid_w + col_label_w * 0.72 + 10);
  const double height = top + std::max(grid_h, 160.0) + 24;
  std::string out = svg::open(id, width, height, "confusion matrix");
  out += svg::text(left + grid_w / 2, 14, h.column_title, 12, "middle", "font-weight=\"bold\"");
  out += svg::text(12, top + grid_h / 2, h.row_title, 12, "middle",
                   "font-weight=\"bold\" transform=\"rotate(-90 12 " + num(top + grid_h / 2) + ")\"");
  out += "\n";
  for (std::size_t c = 0; c < nc; ++c) {
    const double x = left + cell * (double(c) + 0.5), y = top - 6;
    out += svg::text(x, y, h.columns[c], 12, "start",
                     "class=\"col-label\" transform=\"rotate(-45 " + num(x) + " " + num(y) + ")\"");
  }
  out += "\n";
  for (std::size_t r = 0; r < nr; ++r) {
    const double y = top + cell * double(r);
    out += svg::text(left - 6, y + cell / 2 + 4, h.rows[r], 12, "end", "class=\"row-label\"");
    double total = 0;
    if (r < h.counts.size())
      for (double v : h.counts[r]) total += v;
    for (std::size_t c = 0; c < nc; ++c) {
      const double v = r < h.counts.size() && c < h.counts[r].size() ? h.counts[r][c] : 0;
      const double share = total > 0 ? v / total : 0;
      const double x = left + cell * double(c);
      out += "<rect class=\"cell\" x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(cell) + "\" height=\"" +
             num(cell) + "\" fill=\"" + svg::heat_colour(share) + "\" stroke=\"#fff\"><title>" + escape(h.rows[r]) +
             " → " + escape(h.columns[c]) + ": " + format_number(v) + " (" +
             format_number(std::round(share * 1000) / 10) + " % of the row)</title></rect>";
      if (v != 0) {
        std::string label = format_number(v);
        if (svg::text_width(label, font) > cell - 2) label = format_number(std::round(share * 100)) + "%";
        out += svg::text(x + cell / 2, y + cell / 2 + font * 0.36, label, font, "middle",
                         std::string("pointer-events=\"none\" fill=\"") + (share > 0.55 ? "#fff" : "#111") + "\"");
      }
    }
    out += "\n";
  }
  out += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(grid_w) + "\" height=\"" + num(grid_h) +
         "\" fill=\"none\" stroke=\"#999\"/>\n";
  // the colour scale: 0 .. 100 % of the row
  const double sh = std::min(std::max(grid_h, 160.0), 240.0);
  out += "<defs><linearGradient id=\"" + escape(id) + "-scale\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
  for (int k = 0; k <= 10; ++k)
    out += "<stop offset=\"" + num(k * 10) + "%\" stop-color=\"" + svg::heat_colour(k / 10.0) + "\"/>";
  out += "</linearGradient></defs>";
  out += "<rect class=\"scale\" x=\"" + num(scale_x) + "\" y=\"" + num(top) + "\" width=\"14\" height=\"" + num(sh) +
         "\" fill=\"url(#" + escape(id) + "-scale)\" stroke=\"#999\"/>";
  for (int k = 0; k <= 4; ++k) {
    const double y = top + sh * (1 - k / 4.0);
    out += svg::text(scale_x + 18, y + 4, std::to_string(k * 25) + " %", 10);
  }
  out += svg::text(scale_x, top + sh + 16, "of the row", 10);
  out += "\n";
  return out + svg::close();
}

std::string bar_chart_svg(const std::vector<Bar>& bars, const std::string& unit, const std::string& id,
                          const std::string& title) {
  double label_w = 0, note_w = 0, max_v = 0;
  for (const auto& b : bars) {
    label_w = std::max(label_w, svg::text_width(b.label, 12));
    note_w = std::max(note_w, svg::text_width(format_number(b.value) + " " + unit + "  " + b.note, 11));
    if (std::isfinite(b.value)) max_v = std::max(max_v, b.value);
  }
  const double left = label_w + 12, bar_max = 420, row = 20;
  const double width = left + bar_max + 8 + note_w + 8, height = 8 + row * double(bars.size()) + 8;
  std::string out = svg::open(id, width, height, title);
  for (std::size_t k = 0; k < bars.size(); ++k) {
    const auto& b = bars[k];
    const double y = 8 + row * double(k);
    const double w = max_v > 0 && std::isfinite(b.value) ? std::max(0.0, b.value) / max_v * bar_max : 0;
    out += svg::text(left - 6, y + 14, b.label, 12, "end");
    out += "<rect class=\"bar\" x=\"" + num(left) + "\" y=\"" + num(y + 3) + "\" width=\"" + num(std::max(w, 1.0)) +
           "\" height=\"" + num(row - 6) + "\" fill=\"" + svg::series_colour(0) + "\"><title>" + escape(b.label) +
           ": " + format_number(b.value) + " " + escape(unit) + "</title></rect>";
    out += svg::text(left + w + 6, y + 14, format_number(b.value) + " " + unit + (b.note.empty() ? "" : "  " + b.note),
                     11, "start", "fill=\"#444\"") +
           "\n";
  }
  return out + svg::close();
}

}  // namespace homesight::report
