// Loads plugin libraries with Boost.DLL and gates them on the descriptor's ABI version.
#include "homesight/runtime/plugin_loader.h"

#include <dlfcn.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <boost/dll/shared_library.hpp>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "homesight/plugin.h"

namespace fs = std::filesystem;

namespace homesight {

namespace {

// The directory holding libhomesight.so: plugins live in <that dir>/homesight/plugins, both in
// the build tree (build/lib) and when installed (<prefix>/lib).
std::string framework_library_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&plugin_search_path), &info) && info.dli_fname)
    return fs::absolute(fs::path(info.dli_fname)).parent_path().string();
  return "";
}

void add_unique(std::vector<std::string>& v, const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(dir), ec);
  std::string s = ec ? dir : p.string();
  if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
}

// A library's initialisers run inside dlopen, before anything can check the library: one that
// crashes takes the process down. These handlers say which file it was, then die of the same
// signal (the previous handlers are back once the file is loaded).
const char* g_loading = nullptr;
constexpr int kFatalSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

bool g_quiet_crash = false;  // in a probe child: the parent names the file

extern "C" void on_fatal_while_loading(int sig) {
  if (const char* f = g_loading; f && !g_quiet_crash) {
    const char head[] = "homesight: crashed while loading plugin ";
    [[maybe_unused]] ssize_t n = ::write(STDERR_FILENO, head, sizeof head - 1);
    n = ::write(STDERR_FILENO, f, std::strlen(f));
    const char tail[] = " (its initialisers or register function); remove it from the plugin path\n";
    n = ::write(STDERR_FILENO, tail, sizeof tail - 1);
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

class LoadingGuard {
 public:
  explicit LoadingGuard(const std::string& file) {
    g_loading = file.c_str();
    struct sigaction sa {};
    sa.sa_handler = on_fatal_while_loading;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    for (std::size_t i = 0; i < std::size(kFatalSignals); ++i) ::sigaction(kFatalSignals[i], &sa, &previous_[i]);
  }
  ~LoadingGuard() {
    for (std::size_t i = 0; i < std::size(kFatalSignals); ++i) ::sigaction(kFatalSignals[i], &previous_[i], nullptr);
    g_loading = nullptr;
  }
  LoadingGuard(const LoadingGuard&) = delete;
  LoadingGuard& operator=(const LoadingGuard&) = delete;

 private:
  struct sigaction previous_[std::size(kFatalSignals)]{};
};

}  // namespace

bool is_plugin_file_name(const std::string& name) {
  const std::string prefix = "libhomesight_", suffix = ".so";
  return name.size() > prefix.size() + suffix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<std::string> plugin_search_path(const std::vector<std::string>& extra_dirs) {
  std::vector<std::string> dirs;
  std::string lib = framework_library_dir();
  if (!lib.empty()) add_unique(dirs, lib + "/homesight/plugins");
  if (const char* env = std::getenv("HOMESIGHT_PLUGIN_PATH")) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      std::size_t end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      add_unique(dirs, s.substr(start, end - start));
      start = end + 1;
    }
  }
  for (const auto& d : extra_dirs) add_unique(dirs, d);
  return dirs;
}

PluginRecord load_plugin_file(Registry& registry, const std::string& file) {
  PluginRecord rec;
  rec.file = file;
  const LoadingGuard guard(file);
  std::shared_ptr<boost::dll::shared_library> lib;
  try {
    // rtld_now: a missing symbol is reported here, naming the file, not as a crash mid-run.
    lib = std::make_shared<boost::dll::shared_library>(file, boost::dll::load_mode::rtld_now);
  } catch (const std::exception& e) {
    rec.reason = "cannot load " + file + ": " + e.what();
    if (const char* d = dlerror()) rec.reason += std::string(" (") + d + ")";
    return rec;
  }
  if (!lib->has(HOMESIGHT_PLUGIN_SYMBOL)) {
    rec.reason = file + " is not a homesight plugin: it exports no '" HOMESIGHT_PLUGIN_SYMBOL "' descriptor";
    return rec;
  }
  const auto& desc = lib->get<const HomesightPluginDescriptor>(HOMESIGHT_PLUGIN_SYMBOL);
  // Read the ABI version first: it is the one field every ABI puts in the same place.
  rec.abi_version = desc.abi_version;
  if (desc.abi_version != HOMESIGHT_ABI_VERSION) {
    rec.reason = file + " was built for homesight plugin ABI " + std::to_string(desc.abi_version) +
                 ", but this homesight has ABI " + std::to_string(HOMESIGHT_ABI_VERSION) + ": rebuild the plugin";
    return rec;
  }
  rec.name = desc.name ? desc.name : "";
  rec.version = desc.version ? desc.version : "";
  rec.build_tag = desc.build_tag ? desc.build_tag : "";
  if (rec.name.empty() || !desc.register_fn) {
    rec.reason = file + " has a malformed descriptor (missing name or register function)";
    return rec;
  }
  registry.begin_plugin(rec.name, file, lib);
  try {
    desc.register_fn(registry);
  } catch (const std::exception& e) {
    registry.end_plugin();
    rec.reason = file + ": register function threw: " + e.what();
    return rec;
  }
  registry.end_plugin();
  auto errors = registry.take_errors();
  if (!errors.empty()) {
    rec.reason.clear();
    for (const auto& e : errors) rec.reason += (rec.reason.empty() ? "" : "; ") + e;
    rec.loaded = true;  // what did not clash is usable; the clash itself is reported
    rec.conflict = true;
    return rec;
  }
  rec.loaded = true;
  return rec;
}

std::string probe_plugin_file(const std::string& file, double timeout_s) {
  const pid_t pid = ::fork();
  if (pid < 0) return "";  // no child: load it here, as without isolation
  if (pid == 0) {
    g_quiet_crash = true;
    Registry scratch;
    const PluginRecord rec = load_plugin_file(scratch, file);
    ::_exit(rec.loaded ? 0 : 1);  // no atexit handlers or static destructors of the parent's
  }
  // Polled, so that an initialiser that never returns is stopped.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) return "";
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      std::ostringstream limit;
      limit << timeout_s;
      return file + " did not finish loading within " + limit.str() +
             " s in a child process (--isolate-plugins): not loaded";
    }
    ::usleep(2000);
  }
  if (WIFSIGNALED(status)) {
    const char* name = ::strsignal(WTERMSIG(status));
    return file + " crashed while loading in a child process (signal " + std::to_string(WTERMSIG(status)) + ", " +
           (name ? name : "?") + "; its initialisers or register function): not loaded";
  }
  return "";
}

std::vector<PluginRecord> load_plugins(Registry& registry, const std::vector<std::string>& dirs, bool isolate) {
  std::vector<PluginRecord> out;
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      // A folder that does not exist is no error (the search path lists optional places); one
      // that cannot be examined (a symlink loop, no permission) is named.
      if (ec && ec != std::errc::no_such_file_or_directory) {
        PluginRecord rec;
        rec.file = dir;
        rec.reason = "cannot use plugin directory " + dir + ": " + ec.message();
        out.push_back(std::move(rec));
      }
      continue;
    }
    // Only libhomesight_*.so: loading a library runs its initialisers, and a plugin path pointing
    // at /usr/lib would run hundreds of them. Every check takes an error_code: a symlink loop or
    // an unreadable entry is that entry's refusal, not an exception that stops every command.
    std::vector<std::string> files;
    fs::directory_iterator it(dir, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (!is_plugin_file_name(name)) continue;
      std::error_code type_ec;
      const bool regular = it->is_regular_file(type_ec);
      if (type_ec) {
        PluginRecord rec;
        rec.file = it->path().string();
        rec.reason = "cannot load " + rec.file + ": " + type_ec.message();
        out.push_back(std::move(rec));
      } else if (regular) {
        files.push_back(it->path().string());
      }
    }
    if (ec) {
      PluginRecord rec;
      rec.file = dir;
      rec.reason = "cannot list plugin directory " + dir + ": " + ec.message();
      out.push_back(std::move(rec));
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      if (isolate) {
        std::string refused = probe_plugin_file(f);
        if (!refused.empty()) {
          PluginRecord rec;
          rec.file = f;
          rec.reason = std::move(refused);
          rec.crashed = true;
          out.push_back(std::move(rec));
          continue;
        }
      }
      out.push_back(load_plugin_file(registry, f));
    }
  }
  return out;
}

}  // namespace homesight
