#include "algorithms/formats/files.h"

#include <glob.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "homesight/atomic_file.h"
#include "homesight/error.h"

namespace fs = std::filesystem;

namespace homesight::io::files {

namespace {
bool has_glob_chars(const std::string& p) { return p.find_first_of("*?[") != std::string::npos; }

bool extension_matches(const fs::path& p, const std::vector<std::string>& exts) {
  if (exts.empty()) return true;
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return std::find(exts.begin(), exts.end(), e) != exts.end();
}
}  // namespace

std::vector<std::string> expand(const std::string& path, const std::vector<std::string>& exts) {
  std::vector<std::string> out;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    for (const auto& entry : fs::directory_iterator(path, ec))
      if (entry.is_regular_file(ec) && extension_matches(entry.path(), exts)) out.push_back(entry.path().string());
  } else if (fs::is_regular_file(path, ec)) {
    out.push_back(path);
  } else if (has_glob_chars(path)) {
    glob_t g{};
    if (::glob(path.c_str(), 0, nullptr, &g) == 0)
      for (std::size_t i = 0; i < g.gl_pathc; ++i)
        if (fs::is_regular_file(g.gl_pathv[i], ec) && extension_matches(g.gl_pathv[i], exts))
          out.emplace_back(g.gl_pathv[i]);
    ::globfree(&g);
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool exists(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}
std::string not_a_regular_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) return "missing";
  if (ec) return "cannot be examined (" + ec.message() + ")";
  if (st.type() == fs::file_type::directory) return "is a directory";
  if (st.type() != fs::file_type::regular) return "is not a regular file (a FIFO, device or socket)";
  return "";
}

bool is_directory(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec);
}
std::string stem(const std::string& path) { return fs::path(path).stem().string(); }
std::string filename(const std::string& path) { return fs::path(path).filename().string(); }
std::string join(const std::string& dir, const std::string& name) { return (fs::path(dir) / name).string(); }

std::string identity(const std::string& path) {
  std::error_code ec;
  fs::path abs = fs::absolute(path, ec);
  std::string a = ec ? path : abs.lexically_normal().string();
  auto size = fs::file_size(path, ec);
  if (ec) return a + "|missing";
  auto mtime = fs::last_write_time(path, ec);
  if (ec) return a + "|missing";
  auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(mtime.time_since_epoch()).count();
  return a + "|" + std::to_string(size) + "|" + std::to_string(ns);
}

std::string safe_name(const std::string& id) {
  std::string s = id.empty() ? std::string("sample") : id;
  for (char& c : s)
    if (c == '/' || c == '\\' || c == ':' || c == '\0') c = '_';
  if (s == "." || s == "..") s = "_" + s;
  return s;
}

void write_atomic(const std::string& path, const std::function<void(const std::string& temp)>& write) {
  homesight::write_file_atomic(path, write);
}

void write_atomic(const std::string& path, const std::vector<unsigned char>& bytes) {
  homesight::write_file_atomic(path, [&](const std::string& temp) { write_bytes(temp, bytes.data(), bytes.size()); });
}

std::vector<std::string> read_lines(const std::string& path) {
  if (const std::string why = not_a_regular_file(path); !why.empty())
    throw data_error("cannot read " + path + (why == "missing" ? ": no such file" : ": it " + why));
  std::ifstream is(path);
  if (!is) throw data_error("cannot read " + path + ": " + std::strerror(errno));
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(is, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == '#') break;
    if (c == ' ' || c == '\t' || c == ',' || c == '\r' || c == '\n') {
      if (!cur.empty()) out.push_back(std::move(cur)), cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  return out;
}

bool parse_double(const std::string& token, double& out) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && errno != ERANGE;
}

bool parse_int(const std::string& token, long long& out) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(token.c_str(), &end, 10);
  return end == token.c_str() + token.size() && errno != ERANGE;
}

}  // namespace homesight::io::files
