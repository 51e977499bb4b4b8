#pragma once
// Inline SVG building blocks shared by the report's plots and its pipeline graph: coordinates,
// text width estimates and the palettes. Every text that goes into an SVG is escaped.
#include <string>

namespace homesight::report::svg {

// A coordinate with one decimal ("12.5").
std::string num(double v);
// An estimate of the width in pixels of `text` at `font_size` px in a sans-serif font (the
// layout needs one without a browser; it errs on the wide side).
double text_width(const std::string& text, double font_size);
// <svg class="plot" id=ID ...> with a <title> (what a screen reader or a tooltip says).
std::string open(const std::string& id, double width, double height, const std::string& title);
std::string close();
// <text> at (x, y); anchor: start | middle | end; extra: further attributes (already escaped).
std::string text(double x, double y, const std::string& content, double font_size, const std::string& anchor = "start",
                 const std::string& extra = "");
// The k-th colour of a categorical palette (series in a plot).
std::string series_colour(std::size_t k);
// A sequential scale from white (0) to dark blue (1), for heat maps.
std::string heat_colour(double t);

}  // namespace homesight::report::svg
