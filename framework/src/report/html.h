#pragma once
// The small HTML toolkit the report is written with: escaping (every piece of text that comes
// from a run directory — object names, node names, paths, messages — goes through escape()),
// base64 data: URIs for embedded pictures, number formatting and table building.
#include <string>
#include <vector>

#include "homesight/json.h"

namespace homesight::report {

// Text content and attribute values: & < > " ' are replaced by entities.
std::string escape(const std::string& text);
// A fragment identifier / element id made of [A-Za-z0-9_-] only (others become '-').
std::string html_id(const std::string& text);

std::string base64(const std::string& bytes);
// "data:MIME;base64,..." for embedding a file's bytes.
std::string data_uri(const std::string& mime, const std::string& bytes);
// The MIME type of a picture by its extension (png, svg, jpg/jpeg, gif), "" when not a picture.
std::string image_mime(const std::string& path);

// A measure for a table cell: integers as integers, other numbers with 4 significant digits,
// null as "—" (a ratio undefined at that point), strings escaped, bools as true/false.
std::string format_number(double v);
std::string format_value(const Json& v);

// <table> builder: every cell is already HTML (escape text before adding it).
class Table {
 public:
  explicit Table(std::vector<std::string> header, std::string css_class = "");
  // Columns from `first` on hold numbers: right-aligned.
  Table& numeric_from(std::size_t first) {
    numeric_from_ = first;
    return *this;
  }
  void row(std::vector<std::string> cells);
  bool empty() const { return rows_.empty(); }
  std::string html() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::string class_;
  std::size_t numeric_from_ = std::size_t(-1);
};

}  // namespace homesight::report
