// SVG helpers (svg.h).
#include "svg.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "html.h"

namespace homesight::report::svg {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", std::isfinite(v) ? v : 0.0);
  return buf;
}

double text_width(const std::string& text, double font_size) {
  double units = 0;
  for (unsigned char c : text) {
    if ((c & 0xC0) == 0x80) continue;  // UTF-8 continuation byte: counted with its lead byte
    if (c == 'i' || c == 'l' || c == 'j' || c == 't' || c == 'f' || c == '.' || c == ',' || c == ' ' || c == '|')
      units += 0.36;
    else if (c == 'm' || c == 'w' || c == 'M' || c == 'W')
      units += 0.92;
    else if (std::isupper(c))
      units += 0.72;
    else
      units += 0.62;
  }
  return units * font_size + 2;
}

std::string open(const std::string& id, double width, double height, const std::string& title) {
  return "<svg class=\"plot\" id=\"" + escape(id) + "\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) +
         "\" height=\"" + num(height) + "\" viewBox=\"0 0 " + num(width) + " " + num(height) +
         "\" role=\"img\" font-family=\"Helvetica, Arial, sans-serif\"><title>" + escape(title) + "</title>\n";
}

std::string close() { return "</svg>\n"; }

std::string text(double x, double y, const std::string& content, double font_size, const std::string& anchor,
                 const std::string& extra) {
  std::string out = "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + num(font_size) + "\"";
  if (anchor != "start") out += " text-anchor=\"" + anchor + "\"";
  if (!extra.empty()) out += " " + extra;
  return out + ">" + escape(content) + "</text>";
}

std::string series_colour(std::size_t k) {
  static const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                   "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
  return kPalette[k % (sizeof kPalette / sizeof kPalette[0])];
}

std::string heat_colour(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  // white → #c6dbef → #08306b, piecewise linear
  auto mix = [](double a, double b, double s) { return a + (b - a) * s; };
  double r, g, b;
  if (t < 0.35) {
    const double s = t / 0.35;
    r = mix(255, 0xc6, s), g = mix(255, 0xdb, s), b = mix(255, 0xef, s);
  } else {
    const double s = (t - 0.35) / 0.65;
    r = mix(0xc6, 0x08, s), g = mix(0xdb, 0x30, s), b = mix(0xef, 0x6b, s);
  }
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", int(std::lround(r)), int(std::lround(g)), int(std::lround(b)));
  return buf;
}

}  // namespace homesight::report::svg
