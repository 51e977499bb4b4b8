#pragma once
// The report page: a self-contained HTML document (inline CSS, no script, no external
// resource) with a title, notices, a table of contents and one <section> per topic.
#include <string>
#include <vector>

namespace homesight::report {

class Page {
 public:
  explicit Page(std::string title) : title_(std::move(title)) {}
  // Raw HTML under the title (escape text first).
  void lead(std::string html) { lead_ += html; }
  // A warning shown at the top (plain text; escaped here).
  void notice(const std::string& text) { notices_.push_back(text); }
  // <section id=ID><h2>HEADING</h2>BODY</section>; heading is plain text, body is HTML.
  void section(const std::string& id, const std::string& heading, std::string body);
  std::string html() const;

 private:
  struct Section {
    std::string id, heading, body;
  };
  std::string title_, lead_;
  std::vector<std::string> notices_;
  std::vector<Section> sections_;
};

}  // namespace homesight::report
