#include "homesight/runtime/plugin_loader.h"

#include "homesight/plugin.h"

#include <cstdlib>
#include <filesystem>

#include "test_support.h"

using namespace homesight;

TEST_CASE("a plugin built for another ABI is refused with both versions and the file") {
  Registry r;
  PluginRecord rec = load_plugin_file(r, test::test_plugin("wrong_abi"));
  CHECK_FALSE(rec.loaded);
  CHECK(rec.abi_version == 999);
  CHECK(rec.reason.find(test::test_plugin("wrong_abi")) != std::string::npos);
  CHECK(rec.reason.find("ABI 999") != std::string::npos);
  CHECK(rec.reason.find("ABI " + std::to_string(HOMESIGHT_ABI_VERSION)) != std::string::npos);
  CHECK(r.node_types().empty());  // its register function (which aborts) was never called
}

TEST_CASE("a library without the descriptor is reported, naming the file") {
  Registry r;
  PluginRecord rec = load_plugin_file(r, test::test_plugin("no_descriptor"));
  CHECK_FALSE(rec.loaded);
  CHECK(rec.reason.find("libhomesight_test_no_descriptor.so") != std::string::npos);
  CHECK(rec.reason.find("homesight_plugin_descriptor") != std::string::npos);
}

TEST_CASE("a missing library file is reported") {
  Registry r;
  PluginRecord rec = load_plugin_file(r, "/nonexistent/libnothing.so");
  CHECK_FALSE(rec.loaded);
  CHECK(rec.reason.find("/nonexistent/libnothing.so") != std::string::npos);
}

TEST_CASE("two plugins registering one node type: an error naming both files") {
  Registry r;
  PluginRecord a = load_plugin_file(r, test::test_plugin("testnodes"));
  PluginRecord b = load_plugin_file(r, test::test_plugin("duplicate"));
  CHECK(a.loaded);
  CHECK_FALSE(a.conflict);
  CHECK(b.conflict);
  CHECK(b.reason.find("test.noop") != std::string::npos);
  CHECK(b.reason.find("libhomesight_test_testnodes.so") != std::string::npos);
  CHECK(b.reason.find("libhomesight_test_duplicate.so") != std::string::npos);
  CHECK(r.find_node("test.noop")->plugin == "testnodes");  // the first registration stays
}

TEST_CASE("the loaded plugin's nodes know their plugin and keep the library alive") {
  std::shared_ptr<Node> node;
  {
    Registry r;
    load_plugin_file(r, test::test_plugin("testnodes"));
    const NodeType* t = r.find_node("test.scale");
    REQUIRE(t);
    CHECK(t->plugin == "testnodes");
    CHECK(t->file == test::test_plugin("testnodes"));
    node = r.create("test.scale");
  }
  // The registry is gone; the node (code in the plugin) must still be callable and destructible.
  CHECK(node != nullptr);
  node->reset();
  node.reset();
}

TEST_CASE("search path: the build's plugin dir, then $HOMESIGHT_PLUGIN_PATH, then --plugin-path") {
  ::setenv("HOMESIGHT_PLUGIN_PATH", "/tmp/hs-env-a:/tmp/hs-env-b", 1);
  auto dirs = plugin_search_path({"/tmp/hs-cli"});
  ::unsetenv("HOMESIGHT_PLUGIN_PATH");
  REQUIRE(dirs.size() == 4);
  CHECK(dirs[0].find("lib/homesight/plugins") != std::string::npos);
  CHECK(dirs[1] == "/tmp/hs-env-a");
  CHECK(dirs[2] == "/tmp/hs-env-b");
  CHECK(dirs[3] == "/tmp/hs-cli");
}

TEST_CASE("load_plugins loads every libhomesight_*.so of a directory and records refusals") {
  Registry r;
  auto recs = load_plugins(r, {test::test_plugin_dir(), test::test_plugin_dir() + "/bad"});
  int loaded = 0, refused = 0;
  for (const auto& rec : recs) (rec.loaded ? loaded : refused)++;
  CHECK(loaded >= 2);   // testnodes and duplicate (with its conflict)
  CHECK(refused >= 2);  // wrong_abi and no_descriptor
}

TEST_CASE("a library with a missing symbol is refused at load time, naming the file and the symbol") {
  Registry r;
  PluginRecord rec = load_plugin_file(r, test::test_plugin("missing_symbol"));
  CHECK_FALSE(rec.loaded);
  CHECK(rec.reason.find("libhomesight_test_missing_symbol.so") != std::string::npos);
  CHECK(rec.reason.find("homesight_test_function_nobody_defines") != std::string::npos);
}

TEST_CASE("discovery opens only libhomesight_*.so: other libraries in a plugin folder are not loaded") {
  CHECK(is_plugin_file_name("libhomesight_io.so"));
  CHECK_FALSE(is_plugin_file_name("libhomesight_.so"));
  CHECK_FALSE(is_plugin_file_name("libm.so"));
  CHECK_FALSE(is_plugin_file_name("libhomesight_io.so.1"));
  CHECK_FALSE(is_plugin_file_name("homesight_io.so"));
  // A copy of a real plugin under another library's name is not even opened.
  test::TempDir dir("homesight-plugins");
  std::filesystem::copy_file(test::test_plugin_dir() + "/libhomesight_test_testnodes.so", dir / "libother.so");
  Registry r;
  CHECK(load_plugins(r, {dir.path()}).empty());
  CHECK(r.node_types().empty());
}

TEST_CASE("a symlink loop in a plugin folder is that entry's refusal, not an exception") {
  test::TempDir dir("homesight-plugins");
  namespace fs = std::filesystem;
  fs::create_symlink("libhomesight_loop.so", dir / "libhomesight_loop.so");
  fs::create_directory_symlink(".", dir / "self");
  fs::create_symlink(test::test_plugin_dir() + "/libhomesight_test_testnodes.so",
                     dir / "libhomesight_test_testnodes.so");
  Registry r;
  std::vector<PluginRecord> recs;
  REQUIRE_NOTHROW(recs = load_plugins(r, {dir.path()}));
  REQUIRE(recs.size() == 2);
  CHECK_FALSE(recs[0].loaded);
  CHECK(recs[0].reason.find(dir / "libhomesight_loop.so") != std::string::npos);
  CHECK(recs[0].reason.find("symbolic links") != std::string::npos);
  CHECK(recs[1].loaded);  // the good plugin beside it still loads
}

TEST_CASE("a library that crashes while it loads ends the command with a message naming the file") {
  const std::string dir = test::test_plugin_dir() + "/crash";
  const auto r = test::run_cli({"plugins", "--plugin-path", dir});
  INFO(r.out << r.err);
  CHECK(r.exit_code != 0);
  CHECK(r.err.find("crashed while loading plugin " + dir + "/libhomesight_test_crash_on_load.so") != std::string::npos);
}

TEST_CASE("--isolate-plugins: a library that crashes while loading is refused in a child, naming it; the rest load") {
  const std::string crash = test::test_plugin_dir() + "/crash";
  const std::string file = crash + "/libhomesight_test_crash_on_load.so";
  Registry r;
  std::vector<PluginRecord> recs;
  REQUIRE_NOTHROW(recs = load_plugins(r, {crash, test::test_plugin_dir()}, true));  // this process survives
  REQUIRE(recs.size() == 2);
  CHECK_FALSE(recs[0].loaded);
  CHECK(recs[0].crashed);
  CHECK(recs[0].file == file);
  CHECK(recs[0].reason.find(file + " crashed while loading in a child process (signal 11") != std::string::npos);
  CHECK(recs[1].loaded);  // a good plugin is probed, then loaded here
  CHECK_FALSE(recs[1].crashed);
  CHECK_FALSE(r.node_types().empty());

  // From the command line: the flag, or the environment variable; the command carries on.
  for (const auto& [args, env] :
       {std::pair<std::vector<std::string>, std::string>{{"--isolate-plugins", "plugins", "--plugin-path", crash}, ""},
        {{"plugins", "--plugin-path", crash, "--isolate-plugins"}, ""},
        {{"plugins", "--plugin-path", crash}, "HOMESIGHT_ISOLATE_PLUGINS=1"}}) {
    const auto cli = test::run_cli(args, env);
    INFO(cli.out << cli.err);
    CHECK((cli.exit_code >= 0 && cli.exit_code < 128));  // not killed by the signal
    CHECK((cli.out + cli.err).find(file + " crashed while loading in a child process") != std::string::npos);
    CHECK(cli.err.find("homesight: crashed while loading plugin") == std::string::npos);  // the child stays quiet
  }
}

TEST_CASE("an isolated load stops a library whose initialiser never returns") {
  const std::string file = test::test_plugin_dir() + "/hang/libhomesight_test_hang_on_load.so";
  const std::string reason = probe_plugin_file(file, 0.5);
  CHECK(reason.find(file + " did not finish loading within 0.5 s") != std::string::npos);
  // A good plugin probes clean: it may be loaded in this process.
  CHECK(probe_plugin_file(test::test_plugin_dir() + "/libhomesight_test_testnodes.so").empty());
}

TEST_CASE("a plugin directory that is itself a symlink loop is named, not skipped in silence") {
  test::TempDir dir("homesight-plugins");
  std::filesystem::create_symlink(dir / "loop", dir / "loop");
  Registry r;
  std::vector<PluginRecord> recs;
  REQUIRE_NOTHROW(recs = load_plugins(r, {dir / "loop", dir / "absent", test::test_plugin_dir()}));
  REQUIRE(recs.size() == 2);  // the absent folder is no error
  CHECK_FALSE(recs[0].loaded);
  CHECK(recs[0].reason == "cannot use plugin directory " + (dir / "loop") + ": Too many levels of symbolic links");
  CHECK(recs[1].loaded);
}
