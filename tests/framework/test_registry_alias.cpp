// Deprecated node type names (homesight/alias.h): the old name resolves to the new type, is left out
// of the type list, and says once on stderr which type to use.
#include <algorithm>
#include <iostream>
#include <sstream>

#include "homesight/alias.h"
#include "homesight/contract.h"
#include "homesight/node.h"
#include "homesight/registry.h"
#include "test_support.h"

using namespace homesight;

namespace {
class Renamed : public Node {
 public:
  static void declare(Contract& c) { c.doc("a node that was renamed"); }
  void process(ProcessContext&) override {}
};

// Captures std::cerr while it lives.
class CerrCapture {
 public:
  CerrCapture() : old_(std::cerr.rdbuf(buf_.rdbuf())) {}
  ~CerrCapture() { std::cerr.rdbuf(old_); }
  std::string text() const { return buf_.str(); }

 private:
  std::ostringstream buf_;
  std::streambuf* old_;
};
}  // namespace

TEST_CASE("an alias resolves to the new type, once with a warning naming it, and is not listed") {
  Registry r;
  r.node<Renamed>("alias_test.new_name");
  alias_node(r, "alias_test.old_name", "alias_test.new_name");
  CHECK(r.take_errors().empty());

  CerrCapture cerr;
  const NodeType* t = r.find_node("alias_test.old_name");
  REQUIRE(t != nullptr);
  CHECK(t == r.find_node("alias_test.new_name"));
  CHECK(t->contract.type() == "alias_test.new_name");
  CHECK(r.create("alias_test.old_name") != nullptr);
  CHECK(cerr.text() == "warning: node type 'alias_test.old_name' is deprecated; use 'alias_test.new_name'\n");  // once

  const auto types = r.node_types();
  CHECK(std::find(types.begin(), types.end(), "alias_test.new_name") != types.end());
  CHECK(std::find(types.begin(), types.end(), "alias_test.old_name") == types.end());
  REQUIRE(node_aliases(r).size() == 1);
  CHECK(node_aliases(r)[0] == std::make_pair(std::string("alias_test.old_name"), std::string("alias_test.new_name")));
}

TEST_CASE("an alias of a type nobody registered finds nothing; an alias may not take a node's name") {
  Registry r;
  r.node<Renamed>("alias_test.taken");
  alias_node(r, "alias_test.dangling", "alias_test.missing");
  CHECK(r.find_node("alias_test.dangling") == nullptr);
  CHECK_THROWS_AS(r.create("alias_test.dangling"), Error);
  CHECK(r.take_errors().empty());
  alias_node(r, "alias_test.taken", "alias_test.missing");
  const auto errors = r.take_errors();
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].find("'alias_test.taken' is registered twice") != std::string::npos);
  CHECK(r.find_node("alias_test.taken")->contract.type() == "alias_test.taken");
}
