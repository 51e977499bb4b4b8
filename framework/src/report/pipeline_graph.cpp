// A run's pipeline from config.resolved.yaml, and its layered SVG drawing (pipeline_graph.h).
#include "pipeline_graph.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <numeric>

#include "homesight/error.h"
#include "html.h"
#include "svg.h"

namespace homesight::report {

namespace {

std::string scalar(const YAML::Node& n, const char* key) {
  const YAML::Node v = n[key];
  return v && v.IsScalar() ? v.as<std::string>() : std::string();
}

Error graph_error(const std::string& file, const std::string& message) {
  return data_error(message).at(SourceLocation{file, 0, 0});
}

}  // namespace

PipelineGraph read_pipeline_graph(const std::string& yaml_text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw graph_error(file, std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) throw graph_error(file, "not a pipeline (expected a mapping with 'nodes:')");
  PipelineGraph g;
  g.name = scalar(root, "pipeline");
  g.doc = scalar(root, "doc");
  const YAML::Node settings = root["settings"];
  const std::string run_source = settings && settings.IsMap() ? scalar(settings, "run_source") : "";
  const std::string fit_source = settings && settings.IsMap() ? scalar(settings, "fit_source") : "";
  GraphNode source{"source", "", "", false};
  if (const YAML::Node sources = root["sources"]; sources && sources.IsMap()) {
    for (const auto& kv : sources) {
      const std::string name = kv.first.as<std::string>();
      std::string role;
      if (name == run_source) role = "run";
      if (name == fit_source) role += role.empty() ? "fit" : "+fit";
      if (!source.detail.empty()) source.detail += ", ";
      source.detail +=
          name + ": " + (kv.second.IsMap() ? scalar(kv.second, "type") : "?") + (role.empty() ? "" : " (" + role + ")");
    }
  }
  source.type = "current source";
  g.nodes.push_back(source);
  const YAML::Node nodes = root["nodes"];
  if (nodes && !nodes.IsMap()) throw graph_error(file, "'nodes:' is not a mapping");
  std::map<std::string, std::size_t> index{{"source", 0}};
  if (nodes) {
    for (const auto& kv : nodes) {
      const std::string name = kv.first.as<std::string>();
      index[name] = g.nodes.size();
      g.nodes.push_back({name, kv.second.IsMap() ? scalar(kv.second, "type") : "", "", false});
    }
    for (const auto& kv : nodes) {
      const std::size_t to = index[kv.first.as<std::string>()];
      if (!kv.second.IsMap()) continue;
      const YAML::Node inputs = kv.second["inputs"];
      if (!inputs || !inputs.IsMap()) continue;
      for (const auto& in : inputs) {
        std::vector<std::string> refs;
        if (in.second.IsScalar()) refs.push_back(in.second.as<std::string>());
        if (in.second.IsSequence())
          for (const auto& r : in.second)
            if (r.IsScalar()) refs.push_back(r.as<std::string>());
        for (const auto& ref : refs) {
          const auto dot = ref.find('.');
          const std::string node = ref.substr(0, dot), port = dot == std::string::npos ? "" : ref.substr(dot + 1);
          auto it = index.find(node);
          if (it == index.end()) continue;  // not in this file: nothing to draw it from
          g.edges.push_back({it->second, to, port, in.first.as<std::string>()});
        }
      }
    }
  }
  return g;
}

namespace {

struct Box {
  double x = 0, y = 0, w = 0, h = 0;
  std::vector<std::string> in_ports, out_ports;  // in drawing order
  std::map<std::string, double> in_x, out_x;     // port → attach x
};

std::string fill_for(const std::string& type) {
  const std::string prefix = type.substr(0, type.find('.'));
  if (prefix == "io" || type == "current source") return "#eeeeee";
  if (prefix == "segmentation") return "#dbe9f6";
  if (prefix == "features") return "#dcf0dc";
  if (prefix == "classifiers" || prefix == "metrics") return "#fde7cf";
  if (prefix == "fusion" || prefix == "multiview" || prefix == "map") return "#e8def3";
  if (prefix == "eval") return "#f8dcdc";
  return "#f5f5dc";
}

}  // namespace

std::string graph_svg(const PipelineGraph& g, const std::string& id) {
  const std::size_t n = g.nodes.size();
  // depth: longest path from a node without inputs
  std::vector<int> depth(n, 0);
  for (std::size_t pass = 0; pass < n; ++pass) {
    bool changed = false;
    for (const auto& e : g.edges)
      if (e.from != e.to && depth[e.to] < depth[e.from] + 1 && depth[e.from] + 1 < int(n)) {
        depth[e.to] = depth[e.from] + 1;
        changed = true;
      }
    if (!changed) break;
  }
  const int layers = n ? *std::max_element(depth.begin(), depth.end()) + 1 : 0;

  // boxes: wide enough for the name, the type and the port labels
  const double port_font = 10, port_gap = 10, box_h = 40, layer_gap = 118, hgap = 28, margin = 16;
  std::vector<Box> box(n);
  for (const auto& e : g.edges) {
    auto& out = box[e.from].out_ports;
    if (std::find(out.begin(), out.end(), e.from_port) == out.end()) out.push_back(e.from_port);
    auto& in = box[e.to].in_ports;
    if (std::find(in.begin(), in.end(), e.to_port) == in.end()) in.push_back(e.to_port);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const auto& nd = g.nodes[k];
    double w = std::max(svg::text_width(nd.name, 13) * 1.08, svg::text_width(nd.type, 11));
    if (!nd.detail.empty()) w = std::max(w, svg::text_width(nd.detail, 10));
    auto ports_w = [&](const std::vector<std::string>& ports) {
      double s = 0;
      for (const auto& p : ports) s += svg::text_width(p, port_font) + port_gap;
      return s;
    };
    w = std::max({w, ports_w(box[k].in_ports), ports_w(box[k].out_ports)});
    box[k].w = w + 20;
    box[k].h = nd.detail.empty() ? box_h : box_h + 14;
  }

  // order within layers: file order first, then by the mean position of the inputs (barycentre)
  std::vector<std::vector<std::size_t>> layer(layers);
  for (std::size_t k = 0; k < n; ++k) layer[depth[k]].push_back(k);
  std::vector<double> centre(n, 0);
  auto place = [&](int l) {  // side by side, centred on x = 0
    double x = 0;
    for (std::size_t k : layer[l]) x += box[k].w + hgap;
    x = -(x - hgap) / 2;
    for (std::size_t k : layer[l]) {
      box[k].x = x;
      x += box[k].w + hgap;
      centre[k] = box[k].x + box[k].w / 2;
    }
  };
  for (int l = 0; l < layers; ++l) place(l);
  for (int sweep = 0; sweep < 2; ++sweep) {
    for (int l = 1; l < layers; ++l) {
      std::vector<double> key(n, 0);
      for (std::size_t k : layer[l]) {
        double s = 0;
        int c = 0;
        for (const auto& e : g.edges)
          if (e.to == k) s += centre[e.from], ++c;
        key[k] = c ? s / c : centre[k];
      }
      std::stable_sort(layer[l].begin(), layer[l].end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
      place(l);
    }
  }
  double min_x = 0, max_x = 0;
  for (std::size_t k = 0; k < n; ++k) {
    min_x = std::min(min_x, box[k].x);
    max_x = std::max(max_x, box[k].x + box[k].w);
  }
  double y = margin + 4;
  for (int l = 0; l < layers; ++l) {
    double lh = 0;
    for (std::size_t k : layer[l]) {
      box[k].x += margin - min_x;
      box[k].y = y;
      lh = std::max(lh, box[k].h);
    }
    y += lh + layer_gap;
  }
  const double width = max_x - min_x + 2 * margin;
  const double height = y - layer_gap + margin + 4;

  // attach points: one per port, spread over the box, ordered by where the other ends are
  for (std::size_t k = 0; k < n; ++k) {
    Box& b = box[k];
    auto spread = [&](std::vector<std::string>& ports, std::map<std::string, double>& xs, bool in) {
      std::map<std::string, double> other;
      std::map<std::string, int> count;
      for (const auto& e : g.edges) {
        if (in && e.to == k) other[e.to_port] += box[e.from].x + box[e.from].w / 2, ++count[e.to_port];
        if (!in && e.from == k) other[e.from_port] += box[e.to].x + box[e.to].w / 2, ++count[e.from_port];
      }
      std::stable_sort(ports.begin(), ports.end(), [&](const std::string& a, const std::string& c) {
        return other[a] / count[a] < other[c] / count[c];
      });
      // the labels side by side (the box is wide enough for all of them)
      double total = 0;
      for (const auto& p : ports) total += svg::text_width(p, port_font) + port_gap;
      const double slack = std::max(0.0, b.w - total);
      if (ports.size() > 1) {
        // spread over the box rather than bunched in the middle
        const double extra = slack / double(ports.size() + 1);
        double x = b.x + extra;
        for (const auto& p : ports) {
          const double w = svg::text_width(p, port_font) + port_gap;
          xs[p] = x + w / 2;
          x += w + extra;
        }
      } else {
        for (const auto& p : ports) xs[p] = b.x + b.w / 2;
      }
    };
    spread(b.in_ports, b.in_x, true);
    spread(b.out_ports, b.out_x, false);
  }

  std::string out = svg::open(id, width, height, "pipeline " + g.name);
  out += "<defs><marker id=\"" + escape(id) +
         "-arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" orient=\"auto\">"
         "<path d=\"M0,0 L10,5 L0,10 z\" fill=\"#666\"/></marker></defs>\n";
  using svg::num;
  for (const auto& e : g.edges) {
    const Box &a = box[e.from], &b = box[e.to];
    const double x1 = a.out_x.at(e.from_port), y1 = a.y + a.h, x2 = b.in_x.at(e.to_port), y2 = b.y - 1;
    const double dy = std::max(40.0, (y2 - y1) * 0.45);
    out += "<path class=\"edge\" d=\"M" + num(x1) + "," + num(y1) + " C" + num(x1) + "," + num(y1 + dy) + " " +
           num(x2) + "," + num(y2 - dy) + " " + num(x2) + "," + num(y2) + "\" fill=\"none\" stroke=\"" +
           (e.from == 0 ? "#c4c4c4" : "#777") + "\" stroke-width=\"" + (e.from == 0 ? "1" : "1.3") +
           "\" marker-end=\"url(#" + escape(id) + "-arrow)\"><title>" +
           escape(g.nodes[e.from].name + "." + e.from_port + " → " + g.nodes[e.to].name + "." + e.to_port) +
           "</title></path>\n";
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Box& b = box[k];
    const GraphNode& nd = g.nodes[k];
    out += "<g class=\"node\"><title>" + escape(nd.name + (nd.type.empty() ? "" : " (" + nd.type + ")")) + "</title>";
    out += "<rect x=\"" + num(b.x) + "\" y=\"" + num(b.y) + "\" width=\"" + num(b.w) + "\" height=\"" + num(b.h) +
           "\" rx=\"6\" fill=\"" + fill_for(nd.type) + "\" stroke=\"#555\"/>";
    if (nd.trainable)
      out += "<rect x=\"" + num(b.x + 3) + "\" y=\"" + num(b.y + 3) + "\" width=\"" + num(b.w - 6) + "\" height=\"" +
             num(b.h - 6) + "\" rx=\"4\" fill=\"none\" stroke=\"#555\"/>";
    out += svg::text(b.x + b.w / 2, b.y + 17, nd.name, 13, "middle", "font-weight=\"bold\"");
    out += svg::text(b.x + b.w / 2, b.y + 32, nd.type, 11, "middle", "fill=\"#444\"");
    if (!nd.detail.empty()) out += svg::text(b.x + b.w / 2, b.y + 46, nd.detail, 10, "middle", "fill=\"#444\"");
    for (const auto& [port, x] : b.in_x)
      out += svg::text(x, b.y - 5, port, port_font, "middle", "class=\"port\" fill=\"#1f4e79\"");
    for (const auto& [port, x] : b.out_x)
      out += svg::text(x, b.y + b.h + 12, port, port_font, "middle", "class=\"port\" fill=\"#7a3b00\"");
    out += "</g>\n";
  }
  return out + svg::close();
}

}  // namespace homesight::report
