#pragma once
#include <string>
#include <vector>

#include "homesight/registry.h"

namespace homesight {

struct PluginRecord {
  std::string file;
  std::string name, version, build_tag;
  unsigned abi_version = 0;
  bool loaded = false;
  bool conflict = false;  // loaded, but some of what it registers clashes with another plugin
  bool crashed = false;   // refused: loading it crashed or hung in a child (isolation)
  std::string reason;     // why it was refused, or what clashed
};

// Where plugins are looked for, in order: the build's plugin dir (and <exe>/../lib/homesight/
// plugins when installed), each entry of $HOMESIGHT_PLUGIN_PATH, then each --plugin-path.
std::vector<std::string> plugin_search_path(const std::vector<std::string>& extra_dirs);

// Whether a directory entry is a plugin candidate: "libhomesight_*.so".
bool is_plugin_file_name(const std::string& name);
// Load every plugin library (libhomesight_*.so; other files are not opened) in `dirs` into
// `registry`. Refusals (an entry that cannot be examined, a symlink loop) are recorded, not
// thrown. A library that crashes while loading ends the process with a message naming it;
// with `isolate`, each candidate is first loaded in a child process (probe_plugin_file), and one
// that crashes or hangs there is refused, naming it, without being opened here.
std::vector<PluginRecord> load_plugins(Registry& registry, const std::vector<std::string>& dirs, bool isolate = false);
// Loads `file` in a forked child and reports back: empty when the child loaded or refused it
// normally (it is then safe to load here), else why it is refused (a signal, or no answer within
// `timeout_s` seconds: the child is killed).
std::string probe_plugin_file(const std::string& file, double timeout_s = 30);
// Load one library file.
PluginRecord load_plugin_file(Registry& registry, const std::string& file);

}  // namespace homesight
