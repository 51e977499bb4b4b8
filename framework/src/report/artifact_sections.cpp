// What nodes left in artifacts/: the semantic map (its SVG, with the pictures it refers to
// embedded, else its PNG; its objects as a table), other pictures (scene interpretations ...)
// and CSV tables. Every picture is embedded as a data: URI, so the page needs nothing else.
#include <algorithm>
#include <filesystem>

#include "html.h"
#include "inputs.h"
#include "run_sections.h"

namespace fs = std::filesystem;

namespace homesight::report {

namespace {

constexpr std::size_t kMaxPictureBytes = 4u << 20;  // a picture larger than this is linked, not embedded
constexpr std::size_t kMaxPicturesPerDir = 12;
constexpr std::size_t kMaxTableRows = 100;

std::string artifacts(const RunData& run) { return run.dir + "/artifacts"; }

std::string parent_of(const std::string& rel) {
  const auto p = rel.rfind('/');
  return p == std::string::npos ? "" : rel.substr(0, p);
}

std::string file_name(const std::string& rel) {
  const auto p = rel.rfind('/');
  return p == std::string::npos ? rel : rel.substr(p + 1);
}

bool is_semantic_map(const std::string& rel, const char* ext) {
  return file_name(rel) == std::string("semantic_map.") + ext;
}

// The directories (relative to artifacts/) that hold a semantic map.
std::vector<std::string> map_dirs(const std::vector<std::string>& files) {
  std::vector<std::string> dirs;
  for (const auto& f : files)
    if (is_semantic_map(f, "svg") || is_semantic_map(f, "png") || is_semantic_map(f, "json"))
      if (std::find(dirs.begin(), dirs.end(), parent_of(f)) == dirs.end()) dirs.push_back(parent_of(f));
  return dirs;
}

// An SVG picture for an <img>: the files its href / xlink:href attributes name (relative to
// the SVG) are embedded as data: URIs; any other reference (http:, a missing file) is dropped,
// so the picture loads nothing.
std::string self_contained_svg(const std::string& text, const std::string& base_dir) {
  std::string out;
  std::size_t pos = 0;
  while (true) {
    std::size_t h = text.find("href=\"", pos);
    if (h == std::string::npos) break;
    const std::size_t start = h + 6, end = text.find('"', start);
    if (end == std::string::npos) break;
    out.append(text, pos, start - pos);
    const std::string ref = text.substr(start, end - start);
    if (ref.rfind("#", 0) == 0 || ref.rfind("data:", 0) == 0) {
      out += ref;
    } else {
      std::string bytes;
      const std::string mime = image_mime(ref);
      const bool local = ref.find(':') == std::string::npos && !ref.empty() && ref[0] != '/';
      if (local && !mime.empty() && mime != "image/svg+xml" && read_bytes(base_dir + "/" + ref, bytes) &&
          bytes.size() <= kMaxPictureBytes)
        out += data_uri(mime, bytes);
    }
    pos = end;
  }
  out.append(text, pos, std::string::npos);
  return out;
}

std::string figure(const std::string& uri, const std::string& caption, const std::string& css = "figure") {
  return "<div class=\"" + css + "\"><img src=\"" + uri + "\" alt=\"" + escape(caption) + "\"><div class=\"caption\">" +
         escape(caption) + "</div></div>\n";
}

std::string map_objects_table(const Json& m) {
  if (!m.is_object() || !m.contains("objects") || !m["objects"].is_array() || m["objects"].empty()) return "";
  Table t({"id", "label", "confidence", "x (m)", "y (m)", "z (m)", "views"});
  t.numeric_from(2);
  for (const auto& o : m["objects"]) {
    if (!o.is_object()) continue;
    const Json pos = o.contains("position") && o["position"].is_array() ? o["position"] : Json::array();
    auto p = [&](std::size_t k) { return k < pos.size() ? format_value(pos[k]) : std::string(); };
    t.row({format_value(o.value("id", Json())), format_value(o.value("label", Json())),
           format_value(o.value("confidence", Json())), p(0), p(1), p(2), format_value(o.value("views", Json()))});
  }
  std::string what = "objects (" + std::to_string(m["objects"].size()) + ")";
  if (m.contains("sequence") && m["sequence"].is_string()) what += ", sequence " + m["sequence"].get<std::string>();
  return "<details><summary>" + escape(what) + "</summary>" + t.html() + "</details>\n";
}

}  // namespace

std::string semantic_map_section(const RunData& run) {
  const auto files = list_files(artifacts(run));
  std::string out;
  for (const auto& dir : map_dirs(files)) {
    const std::string base = artifacts(run) + (dir.empty() ? "" : "/" + dir);
    const std::string caption = "artifacts/" + (dir.empty() ? "" : dir + "/") + "semantic_map";
    std::string bytes;
    if (read_bytes(base + "/semantic_map.svg", bytes)) {
      out += figure(data_uri("image/svg+xml", self_contained_svg(bytes, base)), caption + ".svg");
    } else if (read_bytes(base + "/semantic_map.png", bytes)) {
      out += figure(data_uri("image/png", bytes), caption + ".png");
    }
    if (file_exists(base + "/semantic_map.json")) {
      try {
        out += map_objects_table(read_json(base + "/semantic_map.json"));
      } catch (const std::exception& e) {
        out += "<div class=\"notice\">" + escape(e.what()) + ": " + escape(caption + ".json") + "</div>\n";
      }
    }
  }
  return out;
}

std::string pictures_section(const RunData& run) {
  const auto files = list_files(artifacts(run));
  const auto maps = map_dirs(files);
  auto in_map_dir = [&](const std::string& f) {
    for (const auto& d : maps)
      if (d.empty() || f.rfind(d + "/", 0) == 0) return true;
    return false;
  };
  std::string out;
  std::string current;
  std::size_t in_dir = 0;
  std::vector<std::string> not_embedded;
  for (const auto& f : files) {
    const std::string mime = image_mime(f);
    if (mime.empty() || in_map_dir(f)) continue;
    const std::string dir = parent_of(f);
    if (dir != current) {
      current = dir;
      in_dir = 0;
      out += "<h3>artifacts/" + escape(dir) + "</h3>\n";
    }
    if (++in_dir > kMaxPicturesPerDir) {
      not_embedded.push_back(f);
      continue;
    }
    std::string bytes;
    if (!read_bytes(artifacts(run) + "/" + f, bytes) || bytes.size() > kMaxPictureBytes) {
      not_embedded.push_back(f);
      continue;
    }
    if (mime == "image/svg+xml") bytes = self_contained_svg(bytes, artifacts(run) + "/" + dir);
    out += figure(data_uri(mime, bytes), file_name(f), "figure gallery");
  }
  if (!not_embedded.empty()) {
    out += "<details><summary>" + std::to_string(not_embedded.size()) + " more pictures, not embedded</summary><ul>";
    for (std::size_t k = 0; k < not_embedded.size() && k < 50; ++k)
      out += "<li>artifacts/" + escape(not_embedded[k]) + "</li>";
    if (not_embedded.size() > 50) out += "<li>... and " + std::to_string(not_embedded.size() - 50) + " more</li>";
    out += "</ul></details>\n";
  }
  return out;
}

std::string artifact_tables_section(const RunData& run) {
  std::string out;
  for (const auto& f : list_files(artifacts(run))) {
    if (f.size() < 4 || f.compare(f.size() - 4, 4, ".csv") != 0) continue;
    std::string text;
    if (!read_bytes(artifacts(run) + "/" + f, text)) continue;
    const auto rows = parse_csv(text);
    if (rows.empty()) continue;
    std::vector<std::string> header;
    for (const auto& h : rows[0]) header.push_back(escape(h));
    Table t(header);
    for (std::size_t r = 1; r < rows.size() && r <= kMaxTableRows; ++r) {
      std::vector<std::string> cells;
      for (const auto& c : rows[r]) cells.push_back(escape(c));
      t.row(cells);
    }
    out += "<h3>artifacts/" + escape(f) + "</h3>\n" + t.html();
    if (rows.size() > kMaxTableRows + 1)
      out += "<p class=\"caption\">first " + std::to_string(kMaxTableRows) + " of " + std::to_string(rows.size() - 1) +
             " rows</p>\n";
  }
  return out;
}

}  // namespace homesight::report
