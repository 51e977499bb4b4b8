// Validate and plan: node types, parameters, wiring, edge types, cycles, settings; then the
// stable topological order.
#include <algorithm>
#include <filesystem>
#include <limits>
#include <regex>

#include "config/loader.h"
#include "config/param_check.h"

namespace homesight::config {

namespace {

const std::vector<std::string> kSourceKeys{"type", "params", "doc"};
const std::vector<std::string> kNodeKeys{"type", "params", "inputs", "cache", "fit_every", "doc"};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// " (did you mean 'x'?)", else the short list of what there is.
std::string hint(const std::string& word, const std::vector<std::string>& names, const std::string& list_intro,
                 const std::string& none) {
  std::string h = did_you_mean(word, names);
  if (!h.empty()) return h;
  if (names.empty()) return none.empty() ? "" : "; " + none;
  if (names.size() <= 8) return "; " + list_intro + ": " + join(names);
  return "";
}

bool is_textual(ParamType t) { return t == ParamType::String || t == ParamType::Enum || t == ParamType::Component; }

}  // namespace

void Loader::validate(Graph& g) {
  g.name = name_.empty() ? std::filesystem::path(files_.front().path).stem().string() : name_;
  g.doc = doc_;
  g.vars = resolved_vars_;

  for (const Stanza& s : sources_) {
    check_name(s, "source");
    SourceConfig c;
    c.name = s.name;
    c.location = s.loc;
    if (!s.body.is_map()) {
      error(s.loc, "source '" + s.name + "' is a map with a 'type' (and 'params'), not " + describe(s.body));
    } else {
      check_keys(s, "source", kSourceKeys);
      if (const YNode* t = s.body.find("type"); t && t->is_scalar()) c.type = t->text;
      if (const NodeType* t = check_type(s, true)) {
        c.type = t->contract.type();  // a deprecated alias becomes the type it names
        c.node_type = t;
        std::map<std::string, SourceLocation> unused;
        c.params = check_stanza_params(s, "source", *t, unused, c.explicit_params);
      }
    }
    g.sources.push_back(std::move(c));
  }

  std::vector<NodeConfig> nodes;
  std::vector<std::vector<Wire>> wires;
  for (const Stanza& s : nodes_) {
    check_name(s, "node");
    if (const SourceConfig* src = g.find_source(s.name))
      error(s.loc, "node '" + s.name + "' has the same name as the source defined at " + src->location.str());
    NodeConfig n;
    n.name = s.name;
    n.location = s.loc;
    wires.emplace_back();
    if (!s.body.is_map()) {
      error(s.loc, "node '" + s.name + "' is a map with a 'type' (and 'params', 'inputs'), not " + describe(s.body));
      nodes.push_back(std::move(n));
      continue;
    }
    check_keys(s, "node", kNodeKeys);
    if (const YNode* t = s.body.find("type"); t && t->is_scalar()) n.type = t->text;
    if (const NodeType* t = check_type(s, false)) {
      n.type = t->contract.type();  // a deprecated alias becomes the type it names
      n.node_type = t;
      n.params = check_stanza_params(s, "node", *t, n.param_locations, n.explicit_params);
    }
    if (const YNode* c = s.body.find("cache"); c && !c->is_null()) {
      Json j = to_json(*c);
      if (j.is_boolean())
        n.cache = j.get<bool>() ? 1 : 0;
      else
        error(c->loc, "node '" + s.name + "': 'cache' is true or false, not " + describe(*c));
    }
    if (const YNode* f = s.body.find("fit_every"); f && !f->is_null()) {
      const Json j = to_json(*f);
      if (!j.is_number_integer() || j.get<long long>() < 1 || j.get<long long>() > 1000000)
        error(f->loc, "node '" + s.name + "': 'fit_every' is an int from 1 to 1000000, not " + describe(*f));
      else if (n.node_type && !n.node_type->contract.is_trainable())
        error(f->loc, "node '" + s.name + "': 'fit_every' applies to trainable nodes, and " + n.type + " is not");
      else
        n.fit_every = int(j.get<long long>());
    }
    check_inputs(s, n, wires.back());
    nodes.push_back(std::move(n));
  }

  g.nodes = nodes;  // file order while checking the wiring
  check_wiring(g, wires);
  order(g, std::move(nodes), wires);
  check_settings(g);
}

bool Loader::check_name(const Stanza& s, const char* what) {
  static const std::regex re("[A-Za-z_][A-Za-z0-9_]*");
  if (!std::regex_match(s.name, re)) {
    error(s.loc, std::string("invalid ") + what + " name '" + s.name +
                     "': names are letters, digits and '_', not starting with a digit");
    return false;
  }
  if (s.name == kSourceRef) {
    error(s.loc, std::string("'source' is reserved (wiring reads the current source as source.<port>): give the ") +
                     what + " another name");
    return false;
  }
  return true;
}

void Loader::check_keys(const Stanza& s, const char* what, const std::vector<std::string>& valid) {
  for (const auto& [k, v] : s.body.entries)
    if (std::find(valid.begin(), valid.end(), k.text) == valid.end())
      error(k.loc, std::string(what) + " '" + s.name + "': unknown key '" + k.text + "'" + did_you_mean(k.text, valid) +
                       "; valid keys: " + join(valid));
}

const NodeType* Loader::check_type(const Stanza& s, bool want_source) {
  const std::string what = std::string(want_source ? "source" : "node") + " '" + s.name + "'";
  const YNode* t = s.body.find("type");
  if (!t || t->is_null()) {
    error(s.loc, what + " has no 'type'");
    return nullptr;
  }
  if (!t->is_scalar()) {
    error(t->loc, what + ": 'type' is a node type name, not " + describe(*t));
    return nullptr;
  }
  const NodeType* nt = registry_.find_node(t->text);
  if (!nt) {
    std::vector<std::string> candidates;
    for (const auto& name : registry_.node_types())
      if (registry_.find_node(name)->contract.is_source() == want_source) candidates.push_back(name);
    error(t->loc, what + ": unknown " + (want_source ? "source" : "node") + " type '" + t->text + "'" +
                      did_you_mean(t->text, candidates));
    return nullptr;
  }
  if (nt->contract.is_source() != want_source) {
    if (want_source)
      error(t->loc, what + ": '" + t->text + "' is not a source type; declare it under 'nodes:'");
    else
      error(t->loc, what + ": '" + t->text +
                        "' is a source type; declare it under 'sources:' and wire its outputs as source.<port>");
    return nullptr;
  }
  return nt;
}

Json Loader::check_stanza_params(const Stanza& s, const char* what, const NodeType& t,
                                 std::map<std::string, SourceLocation>& locations,
                                 std::vector<std::string>& explicit_params) {
  const std::string who = std::string(what) + " '" + s.name + "'";
  const Contract& contract = t.contract;
  Json given = Json::object();
  std::map<std::string, ParamSite> sites;
  if (const YNode* p = s.body.find("params"); p && !p->is_null()) {
    if (!p->is_map()) {
      error(p->loc, who + ": 'params' is a map of name: value, not " + describe(*p));
    } else {
      sites[""] = {p->loc, p->loc};
      std::set<std::string> seen;
      for (const auto& [k, v] : p->entries) {
        if (!seen.insert(k.text).second) continue;  // a duplicate key, reported already
        const ParamSpec* spec = contract.find_param(k.text);
        // Text parameters take any scalar as written: `version: 1.10` stays "1.10".
        append_entry(given, k.text, spec && is_textual(spec->type) && v.is_scalar() ? Json(v.text) : to_json(v));
        sites[k.text] = {k.loc, v.loc};
        locations[k.text] = v.loc;
      }
    }
  }
  Json resolved = check_params(contract, given, registry_, who, sites, s.loc, diags_);
  for (const ParamSpec& p : contract.params())
    if (given.contains(p.name) && !given[p.name].is_null()) explicit_params.push_back(p.name);
  return resolved;
}

void Loader::check_inputs(const Stanza& s, NodeConfig& n, std::vector<Wire>& wires) {
  static const std::regex ref_re("([A-Za-z_][A-Za-z0-9_]*)\\.([A-Za-z_][A-Za-z0-9_]*)");
  const Contract* contract = n.node_type ? &n.node_type->contract : nullptr;
  const std::string owner = "node '" + s.name + "'" + (contract ? " (" + n.type + ")" : "");
  const YNode* in = s.body.find("inputs");
  std::set<std::string> mentioned;
  std::map<std::string, InputBinding> bound;
  if (in && !in->is_null() && !in->is_map()) {
    error(in->loc, owner + ": 'inputs' is a map of port: NODE.PORT (e.g. {x: source.value}), not " + describe(*in));
    return;
  }
  if (in && in->is_map()) {
    for (const auto& [k, v] : in->entries) {
      if (!mentioned.insert(k.text).second) continue;  // a duplicate key, reported already
      const PortSpec* port = contract ? contract->find_input(k.text) : nullptr;
      if (contract && !port)
        error(k.loc, owner + " has no input '" + k.text + "'" +
                         hint(k.text, contract->input_names(), "its inputs are", "it has no inputs"));
      const std::string where = "input '" + k.text + "' of " + owner;
      std::vector<const YNode*> items;
      if (v.is_scalar()) {
        items.push_back(&v);
      } else if (v.is_seq()) {
        if (port && !port->multiple)
          error(v.loc, where + " takes one connection, not a list (only 'multiple' inputs take lists)");
        for (const auto& item : v.items) items.push_back(&item);
      } else {
        error(v.loc, where + ": expected NODE.PORT (e.g. source.value), not " + describe(v));
        continue;
      }
      InputBinding b{k.text, {}, k.loc};
      for (const YNode* item : items) {
        std::smatch m;
        if (!item->is_scalar() || !std::regex_match(item->text, m, ref_re)) {
          error(item->loc, "malformed reference " + (item->is_scalar() ? "'" + item->text + "'" : describe(*item)) +
                               " in " + where + ": expected NODE.PORT, e.g. source.value or other_node.port");
          continue;
        }
        EdgeRef r{m[1].str(), m[2].str(), item->loc};
        b.from.push_back(r);
        wires.push_back(Wire{k.text, r});
      }
      if (port && !b.from.empty()) bound[k.text] = std::move(b);
    }
  }
  if (!contract) return;
  for (const PortSpec& p : contract->inputs()) {
    auto it = bound.find(p.name);
    if (it != bound.end())
      n.inputs.push_back(std::move(it->second));
    else if (!p.optional && !mentioned.count(p.name))
      error(s.loc, owner + ": required input '" + p.name + "' (" + p.type + ") is not connected");
  }
}

void Loader::check_wiring(const Graph& g, const std::vector<std::vector<Wire>>& wires) {
  std::vector<std::string> names{kSourceRef};
  for (const auto& n : g.nodes) names.push_back(n.name);
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    const NodeConfig& n = g.nodes[i];
    for (const Wire& w : wires[i]) {
      const EdgeRef& r = w.from;
      const PortSpec* in = n.node_type ? n.node_type->contract.find_input(w.input) : nullptr;
      const std::string where =
          "input '" + w.input + "' of node '" + n.name + "'" + (n.node_type ? " (" + n.type + ")" : "");
      if (r.node == kSourceRef) {
        check_source_ref(g, where, in, r);
        continue;
      }
      const NodeConfig* up = g.find_node(r.node);
      if (!up) {
        if (g.find_source(r.node))
          error(r.location,
                where + " names source '" + r.node + "': nodes read the current source as 'source." + r.port + "'");
        else
          error(r.location, where + ": unknown node '" + r.node + "'" + did_you_mean(r.node, names));
        continue;
      }
      if (!up->node_type) continue;  // its type is unknown: reported already
      const PortSpec* out = up->node_type->contract.find_output(r.port);
      if (!out) {
        error(r.location,
              "node '" + up->name + "' (" + up->type + ") has no output '" + r.port + "'" +
                  hint(r.port, up->node_type->contract.output_names(), "its outputs are", "it has no outputs"));
        continue;
      }
      if (in && in->type != out->type)
        error(r.location, where + " expects " + in->type + ", but " + r.node + "." + r.port + " is " + out->type);
    }
  }
}

void Loader::check_source_ref(const Graph& g, const std::string& where, const PortSpec* in, const EdgeRef& r) {
  for (const SourceConfig& s : g.sources) {
    if (!s.node_type) continue;
    const PortSpec* out = s.node_type->contract.find_output(r.port);
    if (!out)
      error(r.location, where + ": source '" + s.name + "' (" + s.type + ") has no output '" + r.port + "'" +
                            hint(r.port, s.node_type->contract.output_names(), "its outputs are", "it has no outputs"));
    else if (in && in->type != out->type)
      error(r.location, where + " expects " + in->type + ", but source." + r.port + " is " + out->type + " (source '" +
                            s.name + "', " + s.type + ")");
  }
}

void Loader::order(Graph& g, std::vector<NodeConfig> nodes, const std::vector<std::vector<Wire>>& wires) {
  const std::size_t n = nodes.size();
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < n; ++i) index[nodes[i].name] = i;
  std::vector<std::set<std::size_t>> deps(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const Wire& w : wires[i])
      if (auto it = index.find(w.from.node); w.from.node != kSourceRef && it != index.end()) deps[i].insert(it->second);

  // Kahn's algorithm, always taking the first ready node in file order: a stable order.
  std::vector<bool> placed(n, false);
  std::vector<std::size_t> order;
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < n && !progress; ++i) {
      if (placed[i]) continue;
      if (std::all_of(deps[i].begin(), deps[i].end(), [&](std::size_t d) { return placed[d]; })) {
        placed[i] = true;
        order.push_back(i);
        progress = true;
      }
    }
  }

  // What is left lies on a cycle or downstream of one. Walk upstream from each leftover node
  // until a node repeats: that loop is a cycle. Report each cycle once, in dataflow order.
  std::vector<bool> handled = placed;
  for (std::size_t start = 0; start < n; ++start) {
    while (!handled[start]) {
      std::vector<std::size_t> path;
      std::map<std::size_t, std::size_t> pos;
      std::size_t cur = start;
      bool dead_end = false;
      while (!pos.count(cur)) {
        pos[cur] = path.size();
        path.push_back(cur);
        auto next = std::find_if(deps[cur].begin(), deps[cur].end(), [&](std::size_t d) { return !handled[d]; });
        if (next == deps[cur].end()) {  // only downstream of a cycle already reported
          handled[cur] = true;
          dead_end = true;
          break;
        }
        cur = *next;
      }
      if (dead_end) continue;
      std::vector<std::size_t> cycle(path.begin() + static_cast<std::ptrdiff_t>(pos[cur]), path.end());
      std::reverse(cycle.begin(), cycle.end());  // producer before consumer
      std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
      std::string text;
      for (std::size_t c : cycle) text += nodes[c].name + " -> ";
      error(nodes[cycle.front()].location, "cycle: " + text + nodes[cycle.front()].name);
      for (std::size_t c : cycle) handled[c] = true;
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!placed[i]) order.push_back(i);

  g.nodes.clear();
  for (std::size_t i : order) g.nodes.push_back(std::move(nodes[i]));
}

void Loader::check_settings(Graph& g) {
  Settings& st = g.settings;
  auto text_of = [&](const char* key, std::string& out) -> const YNode* {
    auto it = settings_.find(key);
    if (it == settings_.end()) return nullptr;
    const YNode& v = it->second.second;
    if (!v.is_scalar()) {
      error(v.is_null() ? it->second.first : v.loc, std::string("settings.") + key + " is a name, not " + describe(v));
      return nullptr;
    }
    out = v.text;
    return &v;
  };
  std::string text;
  if (const YNode* v = text_of("on_error", text)) {
    if (text == "skip")
      st.on_error = OnError::Skip;
    else if (text == "abort")
      st.on_error = OnError::Abort;
    else
      error(v->loc,
            "settings.on_error must be skip or abort, not \"" + text + "\"" + did_you_mean(text, {"skip", "abort"}));
  }
  if (auto it = settings_.find("threads"); it != settings_.end()) {
    const YNode& v = it->second.second;
    Json j = v.is_scalar() ? to_json(v) : Json();
    if (j.is_number_integer() && j.get<long long>() >= 1 && j.get<long long>() <= kMaxThreads)
      st.threads = j.get<int>();
    else
      error(v.is_null() ? it->second.first : v.loc,
            "settings.threads must be an int from 1 to " + std::to_string(kMaxThreads) + ", not " + describe(v));
  }

  std::vector<std::string> source_names;
  for (const auto& s : g.sources) source_names.push_back(s.name);
  const std::string listed = source_names.empty() ? "" : " (sources: " + join(source_names) + ")";
  SourceLocation sources_at{files_.front().path, 1, 1};
  if (const YNode* k = files_.front().root.find_key("sources"))
    sources_at = k->loc;
  else if (!g.sources.empty())
    sources_at = g.sources.front().location;

  const YNode* run = text_of("run_source", st.run_source);
  if (g.sources.empty()) {
    if (files_.front().shape_ok)  // else the file's shape was the problem, reported already
      error(sources_at, "the pipeline has no sources: add a 'sources:' map, e.g. `sources: {test: {type: io.pcd}}`");
  } else if (run) {
    if (!g.find_source(st.run_source))
      error(run->loc, "settings.run_source: no source named '" + st.run_source + "'" +
                          did_you_mean(st.run_source, source_names) + listed);
  } else if (!g.find_source(st.run_source)) {
    if (g.sources.size() == 1)
      st.run_source = g.sources.front().name;
    else
      error(sources_at,
            "which source does the run stream? There is no source named 'test'; set settings.run_source" + listed);
  }

  const YNode* fit = text_of("fit_source", st.fit_source);
  if (fit && !g.sources.empty() && !g.find_source(st.fit_source)) {
    error(fit->loc, "settings.fit_source: no source named '" + st.fit_source + "'" +
                        did_you_mean(st.fit_source, source_names) + listed);
  } else if (!fit && !g.sources.empty() && !g.find_source(st.fit_source)) {
    for (const NodeConfig& n : g.nodes)
      if (n.node_type && n.node_type->contract.is_trainable()) {
        error(n.location, "node '" + n.name + "' (" + n.type + ") is trainable, but there is no fit source '" +
                              st.fit_source + "': add a source named 'train' or set settings.fit_source" + listed);
        break;
      }
  }
}

}  // namespace homesight::config
