#pragma once
// Reading what the report is made of: JSON files (an error names the file), raw bytes, CSV
// tables, and the pictures a directory holds.
#include <string>
#include <vector>

#include "homesight/json.h"

namespace homesight::report {

bool file_exists(const std::string& path);
// The whole file, or false when it cannot be read.
bool read_bytes(const std::string& path, std::string& out);
// Parses PATH; throws Error(Data) naming the file when it is unreadable or not JSON.
Json read_json(const std::string& path);

// RFC 4180 CSV: quoted fields may hold commas, quotes ("") and newlines.
std::vector<std::vector<std::string>> parse_csv(const std::string& text);

// Files under DIR (recursively), relative to DIR, sorted.
std::vector<std::string> list_files(const std::string& dir);

}  // namespace homesight::report
