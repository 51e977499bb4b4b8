#include "map_render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgproc.hpp>

namespace homesight::fusion {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.42;
constexpr int kPad = 4;
constexpr double kMarker = 6.0;  // marker radius, pixels

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

cv::Scalar kind_colour(MapLabelKind k) {  // BGR
  switch (k) {
    case MapLabelKind::Decided:
      return {40, 140, 30};
    case MapLabelKind::Undecided:
      return {0, 140, 240};
    default:
      return {120, 120, 120};
  }
}
std::string svg_colour(const cv::Scalar& c) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", int(c[2]), int(c[1]), int(c[0]));
  return buf;
}

cv::Mat thumbnail(const cv::Mat& snap, int side) {
  if (snap.empty() || side <= 0) return {};
  const double s = double(side) / double(std::max(snap.cols, snap.rows));
  cv::Mat out;
  cv::resize(snap, out,
             cv::Size(std::max(1, int(std::lround(snap.cols * s))), std::max(1, int(std::lround(snap.rows * s)))), 0, 0,
             cv::INTER_AREA);
  return out;
}

// The legend's entries, and its width next to a 1 m scale bar of `s` pixels.
const char* const kLegend[] = {"robot trail", "floor seen", "decided", "undecided", "unknown"};
double legend_width(double s) {
  double w = s + 50;
  for (const char* t : kLegend) w += 16 + cv::getTextSize(t, kFont, kFontScale, 1, nullptr).width + 18;
  return w;
}

// The point of box b nearest to p.
Eigen::Vector2d nearest_on(const Box& b, const Eigen::Vector2d& p) {
  return {std::clamp(p.x(), b.x0, b.x1), std::clamp(p.y(), b.y0, b.y1)};
}
}  // namespace

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&apos;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

namespace {
// Does the segment a-b cross box b (Liang-Barsky clipping)?
bool segment_hits(const Eigen::Vector2d& a, const Eigen::Vector2d& e, const Box& b) {
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = e - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - b.x0, b.x1 - a.x(), a.y() - b.y0, b.y1 - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] <= 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 >= t1) return false;
  }
  return true;
}
}  // namespace

std::vector<Box> place_labels(const std::vector<LabelRequest>& req, double marker_radius, double gap) {
  std::vector<Box> markers, placed;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> leaders;
  for (const auto& r : req)
    markers.push_back({r.anchor.x() - marker_radius, r.anchor.y() - marker_radius, r.anchor.x() + marker_radius,
                       r.anchor.y() + marker_radius});
  const int directions = 16, strict_rings = 30;
  for (const auto& r : req) {
    bool done = false;
    for (int ring = 0; !done; ++ring) {
      // The first rings also keep the leader line (marker to box) clear of other boxes and the box
      // clear of other leaders; farther out only boxes and markers count.
      const bool strict = ring < strict_rings;
      const double d = marker_radius + gap + 8.0 * (strict ? ring : ring - strict_rings);
      for (int k = 0; k < directions && !done; ++k) {
        // Start up-right (-45° in image coordinates, y down) and go round.
        const double a = -kPi / 4 + 2 * kPi * k / directions;
        const Eigen::Vector2d dir(std::cos(a), std::sin(a));
        // The box touches the ray's end with the side facing the anchor.
        const Eigen::Vector2d c = r.anchor + d * dir + Eigen::Vector2d(dir.x() * r.width / 2, dir.y() * r.height / 2);
        const Box b{c.x() - r.width / 2, c.y() - r.height / 2, c.x() + r.width / 2, c.y() + r.height / 2};
        bool free = true;
        for (const Box& o : placed) free = free && !o.intersects(b);
        for (const Box& m : markers) free = free && !m.intersects(b);
        const Eigen::Vector2d end = nearest_on(b, r.anchor);
        if (free && strict) {
          for (const Box& o : placed) free = free && !segment_hits(r.anchor, end, o);
          for (const auto& [la, le] : leaders) free = free && !segment_hits(la, le, b);
        }
        if (free) {
          placed.push_back(b);
          leaders.emplace_back(r.anchor, end);
          done = true;
        }
      }
    }
  }
  return placed;
}

MapPicture draw_map(const MapPictureInput& in) {
  const double s = in.pixels_per_metre;
  auto to_px = [&](const Eigen::Vector2d& m) { return Eigen::Vector2d(m.x() * s, -m.y() * s); };  // y up on the map

  // Label boxes: sizes from the text and the thumbnail.
  struct Label {
    std::string line1, line2;
    cv::Mat thumb;
    int text_w = 0, text_h = 0, baseline = 0;
  };
  std::vector<Label> labels(in.objects.size());
  std::vector<LabelRequest> req(in.objects.size());
  for (std::size_t i = 0; i < in.objects.size(); ++i) {
    const auto& o = in.objects[i];
    Label& l = labels[i];
    l.line1 = "#" + std::to_string(o.id) + " " + o.label;
    l.line2 = (o.kind == MapLabelKind::Unknown ? std::string("-") : fmt("%.2f", o.confidence)) + ", " +
              std::to_string(o.views) + (o.views == 1 ? " view" : " views");
    l.thumb = thumbnail(o.snapshot, in.thumbnail);
    int b1 = 0, b2 = 0;
    const cv::Size t1 = cv::getTextSize(l.line1, kFont, kFontScale, 1, &b1);
    const cv::Size t2 = cv::getTextSize(l.line2, kFont, kFontScale, 1, &b2);
    l.text_w = std::max(t1.width, t2.width);
    l.text_h = std::max(t1.height, t2.height);
    l.baseline = std::max(b1, b2);
    const int text_block = 2 * (l.text_h + l.baseline) + kPad;
    req[i].anchor = to_px(o.position);
    req[i].width = kPad + (l.thumb.empty() ? 0 : l.thumb.cols + kPad) + l.text_w + kPad;
    req[i].height = 2 * kPad + std::max(l.thumb.empty() ? 0 : l.thumb.rows, text_block);
  }
  std::vector<Box> boxes = place_labels(req, kMarker);

  // Canvas bounds: everything drawn, plus a margin and a title band.
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  auto grow = [&](double x, double y) {
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  };
  for (const auto& c : in.floor_cells) {
    grow(c.first * in.cell_size * s, -(c.second + 1) * in.cell_size * s);
    grow((c.first + 1) * in.cell_size * s, -c.second * in.cell_size * s);
  }
  for (const auto& t : in.trail) {
    const auto p = to_px(t);
    grow(p.x(), p.y());
  }
  for (const auto& b : boxes) grow(b.x0, b.y0), grow(b.x1, b.y1);
  for (const auto& r : req)
    grow(r.anchor.x() - kMarker, r.anchor.y() - kMarker), grow(r.anchor.x() + kMarker, r.anchor.y() + kMarker);
  if (x0 > x1) x0 = y0 = 0, x1 = y1 = 100;
  const double margin = 20, title_band = 28, legend_band = 30;
  const double ox = margin - x0, oy = margin + title_band - y0;
  const int W = std::max(int(std::ceil(x1 - x0 + 2 * margin)), int(std::ceil(2 * margin + legend_width(s)))),
            H = int(std::ceil(y1 - y0 + 2 * margin + title_band + legend_band));
  auto shift = [&](const Eigen::Vector2d& p) { return Eigen::Vector2d(p.x() + ox, p.y() + oy); };
  for (auto& b : boxes) b.x0 += ox, b.x1 += ox, b.y0 += oy, b.y1 += oy;
  auto cvp = [](const Eigen::Vector2d& p) { return cv::Point(int(std::lround(p.x())), int(std::lround(p.y()))); };

  MapPicture out;
  out.boxes = boxes;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  std::string svg;
  svg += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"" +
         std::to_string(W) + "\" height=\"" + std::to_string(H) + "\" viewBox=\"0 0 " + std::to_string(W) + " " +
         std::to_string(H) + "\" font-family=\"Helvetica, Arial, sans-serif\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";

  // Floor seen: cells, merged into runs along x for the SVG.
  const cv::Scalar floor_c(222, 222, 222);
  std::vector<std::pair<int, int>> cells = in.floor_cells;
  std::sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second < b.second : a.first < b.first;
  });
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  svg += "<g id=\"floor\" fill=\"" + svg_colour(floor_c) + "\">\n";
  const double cs = in.cell_size * s;
  for (std::size_t i = 0; i < cells.size();) {
    std::size_t j = i + 1;
    while (j < cells.size() && cells[j].second == cells[i].second && cells[j].first == cells[j - 1].first + 1) ++j;
    const double px0 = cells[i].first * cs + ox, px1 = (cells[j - 1].first + 1) * cs + ox;
    const double py0 = -(cells[i].second + 1) * cs + oy, py1 = -cells[i].second * cs + oy;
    cv::rectangle(img, cv::Point(int(std::floor(px0)), int(std::floor(py0))),
                  cv::Point(int(std::ceil(px1)) - 1, int(std::ceil(py1)) - 1), floor_c, cv::FILLED);
    svg += "<rect x=\"" + fmt("%.1f", px0) + "\" y=\"" + fmt("%.1f", py0) + "\" width=\"" + fmt("%.1f", px1 - px0) +
           "\" height=\"" + fmt("%.1f", py1 - py0) + "\"/>\n";
    i = j;
  }
  svg += "</g>\n";

  // 1 m grid over the drawn area, faint.
  const cv::Scalar grid_c(236, 236, 236);
  svg += "<g id=\"grid\" stroke=\"" + svg_colour(grid_c) + "\" stroke-width=\"1\">\n";
  for (int gx = int(std::floor(x0 / s)); gx <= int(std::ceil(x1 / s)); ++gx) {
    const double px = gx * s + ox;
    cv::line(img, cv::Point(int(px), int(margin + title_band)), cv::Point(int(px), H - int(margin + legend_band)),
             grid_c, 1);
    svg += "<line x1=\"" + fmt("%.1f", px) + "\" y1=\"" + fmt("%.1f", margin + title_band) + "\" x2=\"" +
           fmt("%.1f", px) + "\" y2=\"" + fmt("%.1f", H - margin - legend_band) + "\"/>\n";
  }
  for (int gy = int(std::floor(y0 / s)); gy <= int(std::ceil(y1 / s)); ++gy) {
    const double py = gy * s + oy;
    if (py < margin + title_band || py > H - margin - legend_band) continue;
    cv::line(img, cv::Point(int(margin), int(py)), cv::Point(W - int(margin), int(py)), grid_c, 1);
    svg += "<line x1=\"" + fmt("%.1f", margin) + "\" y1=\"" + fmt("%.1f", py) + "\" x2=\"" + fmt("%.1f", W - margin) +
           "\" y2=\"" + fmt("%.1f", py) + "\"/>\n";
  }
  svg += "</g>\n";

  // The robot's trail in red, a dot where it started.
  const cv::Scalar trail_c(30, 30, 220);
  if (!in.trail.empty()) {
    std::vector<cv::Point> pts;
    std::string path;
    for (const auto& t : in.trail) {
      const auto p = shift(to_px(t));
      pts.push_back(cvp(p));
      path += fmt("%.1f", p.x()) + "," + fmt("%.1f", p.y()) + " ";
    }
    cv::polylines(img, pts, false, trail_c, 2, cv::LINE_AA);
    cv::circle(img, pts.front(), 4, trail_c, cv::FILLED, cv::LINE_AA);
    svg += "<polyline id=\"trail\" fill=\"none\" stroke=\"" + svg_colour(trail_c) + "\" stroke-width=\"2\" points=\"" +
           path + "\"/>\n";
    svg += "<circle cx=\"" + std::to_string(pts.front().x) + "\" cy=\"" + std::to_string(pts.front().y) +
           "\" r=\"4\" fill=\"" + svg_colour(trail_c) + "\"/>\n";
  }

  // Objects: leader lines first (under everything), then markers, then the label boxes.
  svg += "<g id=\"objects\">\n";
  for (std::size_t i = 0; i < in.objects.size(); ++i) {
    const auto m = shift(req[i].anchor);
    out.markers.push_back(m);
    const auto e = nearest_on(boxes[i], m);
    cv::line(img, cvp(m), cvp(e), cv::Scalar(150, 150, 150), 1, cv::LINE_AA);
    svg += "<line x1=\"" + fmt("%.1f", m.x()) + "\" y1=\"" + fmt("%.1f", m.y()) + "\" x2=\"" + fmt("%.1f", e.x()) +
           "\" y2=\"" + fmt("%.1f", e.y()) + "\" stroke=\"#969696\" stroke-width=\"1\"/>\n";
  }
  for (std::size_t i = 0; i < in.objects.size(); ++i) {
    const auto& o = in.objects[i];
    const cv::Scalar c = kind_colour(o.kind);
    const auto m = out.markers[i];
    cv::circle(img, cvp(m), int(kMarker), c, cv::FILLED, cv::LINE_AA);
    cv::circle(img, cvp(m), int(kMarker), cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    svg += "<circle cx=\"" + fmt("%.1f", m.x()) + "\" cy=\"" + fmt("%.1f", m.y()) + "\" r=\"" + fmt("%.0f", kMarker) +
           "\" fill=\"" + svg_colour(c) + "\" stroke=\"#282828\"/>\n";
  }
  for (std::size_t i = 0; i < in.objects.size(); ++i) {
    const auto& o = in.objects[i];
    const Label& l = labels[i];
    const Box& b = boxes[i];
    const cv::Scalar c = kind_colour(o.kind);
    const cv::Point p0(int(std::lround(b.x0)), int(std::lround(b.y0))),
        p1(int(std::lround(b.x1)) - 1, int(std::lround(b.y1)) - 1);
    cv::rectangle(img, p0, p1, cv::Scalar(255, 255, 255), cv::FILLED);
    cv::rectangle(img, p0, p1, c, 1);
    svg += "<g class=\"label\" id=\"object-" + std::to_string(o.id) + "\">\n";
    svg += "<rect x=\"" + fmt("%.1f", b.x0) + "\" y=\"" + fmt("%.1f", b.y0) + "\" width=\"" + fmt("%.1f", b.width()) +
           "\" height=\"" + fmt("%.1f", b.height()) + "\" fill=\"#ffffff\" stroke=\"" + svg_colour(c) + "\"/>\n";
    int tx = p0.x + kPad;
    if (!l.thumb.empty()) {
      const int ty = p0.y + kPad;
      const cv::Rect dst(tx, ty, l.thumb.cols, l.thumb.rows);
      const cv::Rect clip = dst & cv::Rect(0, 0, img.cols, img.rows);
      if (clip.area() > 0) l.thumb(cv::Rect(clip.x - dst.x, clip.y - dst.y, clip.width, clip.height)).copyTo(img(clip));
      if (!o.snapshot_path.empty())
        svg += "<image x=\"" + std::to_string(tx) + "\" y=\"" + std::to_string(ty) + "\" width=\"" +
               std::to_string(l.thumb.cols) + "\" height=\"" + std::to_string(l.thumb.rows) + "\" href=\"" +
               xml_escape(o.snapshot_path) + "\" xlink:href=\"" + xml_escape(o.snapshot_path) + "\"/>\n";
      tx += l.thumb.cols + kPad;
    }
    const int line_h = l.text_h + l.baseline;
    const int ty1 = p0.y + kPad + l.text_h, ty2 = ty1 + line_h + kPad / 2;
    cv::putText(img, l.line1, cv::Point(tx, ty1), kFont, kFontScale, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
    cv::putText(img, l.line2, cv::Point(tx, ty2), kFont, kFontScale, cv::Scalar(90, 90, 90), 1, cv::LINE_AA);
    // Hershey simplex at 0.42 is about 13 px per em: SVG text of the same size fits the box.
    svg += "<text x=\"" + std::to_string(tx) + "\" y=\"" + std::to_string(ty1) +
           "\" font-size=\"12\" fill=\"#141414\">" + xml_escape(l.line1) + "</text>\n";
    svg += "<text x=\"" + std::to_string(tx) + "\" y=\"" + std::to_string(ty2) +
           "\" font-size=\"11\" fill=\"#5a5a5a\">" + xml_escape(l.line2) + "</text>\n";
    svg += "</g>\n";
    out.texts.push_back(l.line1);
  }
  svg += "</g>\n";

  // Title and legend: a 1 m scale bar, what the colours mean.
  const std::string title = in.title.empty() ? "semantic map" : in.title;
  cv::putText(img, title, cv::Point(int(margin), int(margin) + 12), kFont, 0.55, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  svg += "<text x=\"" + fmt("%.0f", margin) + "\" y=\"" + fmt("%.0f", margin + 12) + "\" font-size=\"15\">" +
         xml_escape(title) + "</text>\n";
  const int ly = H - int(margin) - 8;
  const int lx = int(margin);
  cv::line(img, cv::Point(lx, ly), cv::Point(lx + int(s), ly), cv::Scalar(0, 0, 0), 2);
  cv::putText(img, "1 m", cv::Point(lx + int(s) + 6, ly + 4), kFont, kFontScale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  svg += "<line x1=\"" + std::to_string(lx) + "\" y1=\"" + std::to_string(ly) + "\" x2=\"" +
         std::to_string(lx + int(s)) + "\" y2=\"" + std::to_string(ly) + "\" stroke=\"#000000\" stroke-width=\"2\"/>\n";
  svg += "<text x=\"" + std::to_string(lx + int(s) + 6) + "\" y=\"" + std::to_string(ly + 4) +
         "\" font-size=\"12\">1 m</text>\n";
  struct Key {
    const char* text;
    cv::Scalar colour;
  };
  const Key keys[] = {{kLegend[0], trail_c},
                      {kLegend[1], floor_c},
                      {kLegend[2], kind_colour(MapLabelKind::Decided)},
                      {kLegend[3], kind_colour(MapLabelKind::Undecided)},
                      {kLegend[4], kind_colour(MapLabelKind::Unknown)}};
  int kx = lx + int(s) + 50;
  for (const Key& k : keys) {
    cv::rectangle(img, cv::Point(kx, ly - 6), cv::Point(kx + 12, ly + 4), k.colour, cv::FILLED);
    cv::putText(img, k.text, cv::Point(kx + 16, ly + 4), kFont, kFontScale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    svg += "<rect x=\"" + std::to_string(kx) + "\" y=\"" + std::to_string(ly - 6) +
           "\" width=\"12\" height=\"10\" fill=\"" + svg_colour(k.colour) + "\"/>\n";
    svg += "<text x=\"" + std::to_string(kx + 16) + "\" y=\"" + std::to_string(ly + 4) + "\" font-size=\"12\">" +
           k.text + "</text>\n";
    kx += 16 + cv::getTextSize(k.text, kFont, kFontScale, 1, nullptr).width + 18;
  }
  svg += "</svg>\n";
  out.png = img;
  out.svg = std::move(svg);
  return out;
}

}  // namespace homesight::fusion
