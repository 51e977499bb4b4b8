// The report page (page.h).
#include "page.h"

#include "html.h"

namespace homesight::report {

namespace {

const char* kStyle = R"(
body { font-family: Helvetica, Arial, sans-serif; font-size: 14px; color: #222; margin: 0; background: #fafafa; }
main { max-width: 1220px; margin: 0 auto; padding: 12px 24px 40px; background: #fff; }
h1 { font-size: 24px; margin: 12px 0 4px; }
h2 { font-size: 19px; border-bottom: 2px solid #ddd; padding-bottom: 3px; margin-top: 30px; }
h3 { font-size: 15px; margin: 18px 0 6px; }
p.lead { color: #555; margin: 2px 0; }
nav { margin: 10px 0; font-size: 13px; }
nav a { margin-right: 12px; color: #1f4e79; text-decoration: none; }
nav a:hover, a:hover { text-decoration: underline; }
a { color: #1f4e79; }
table { border-collapse: collapse; margin: 6px 0 12px; font-size: 13px; display: block; max-width: 100%; overflow-x: auto; }
th, td { border: 1px solid #ddd; padding: 3px 8px; text-align: left; vertical-align: top; }
th { background: #f0f0f0; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; }
tbody tr:nth-child(even) { background: #f8f8f8; }
.notice { background: #fff4ce; border: 1px solid #e0c060; padding: 6px 10px; margin: 6px 0; }
.ok { color: #1a7f37; } .bad { color: #b42318; font-weight: bold; }
svg.plot { max-width: 100%; height: auto; display: block; margin: 6px 0 14px; }
.figure { display: inline-block; vertical-align: top; margin: 0 18px 12px 0; }
.figure img { max-width: 100%; border: 1px solid #ddd; }
.gallery img { max-width: 300px; max-height: 240px; }
.caption { font-size: 12px; color: #555; }
details { margin: 6px 0; } summary { cursor: pointer; color: #1f4e79; }
pre { background: #f6f6f6; border: 1px solid #e2e2e2; padding: 8px; overflow-x: auto; font-size: 12px; }
footer { color: #888; font-size: 12px; margin-top: 30px; }
)";

}  // namespace

void Page::section(const std::string& id, const std::string& heading, std::string body) {
  sections_.push_back({html_id(id), heading, std::move(body)});
}

std::string Page::html() const {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  // No network: only inline styles and data: images may load.
  out +=
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; img-src "
      "data:\">\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += "<title>" + escape(title_) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<main>\n";
  out += "<h1>" + escape(title_) + "</h1>\n" + lead_;
  for (const auto& n : notices_) out += "<div class=\"notice\">" + escape(n) + "</div>\n";
  if (!sections_.empty()) {
    out += "<nav>";
    for (const auto& s : sections_) out += "<a href=\"#" + s.id + "\">" + escape(s.heading) + "</a>";
    out += "</nav>\n";
  }
  for (const auto& s : sections_)
    out += "<section id=\"" + s.id + "\">\n<h2>" + escape(s.heading) + "</h2>\n" + s.body + "</section>\n";
  out +=
      "<footer>written by <code>homesight report</code>; self-contained: no script, no external resource.</footer>\n";
  return out + "</main>\n</body>\n</html>\n";
}

}  // namespace homesight::report
