#include "executor/files.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <cstdio>
#include <filesystem>

#include "homesight/atomic_file.h"
#include "homesight/error.h"

namespace fs = std::filesystem;

namespace homesight::exec {

std::string temp_path_for(const std::string& path) { return temp_path_beside(path); }

static void make_parent(const std::string& path) {
  fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    fs::create_directories(parent, ec);
  }
}

bool try_write_file_atomic(const std::string& path, const std::string& content) {
  try {
    homesight::write_file_atomic(path, content, /*sync=*/false);  // sealed: a torn entry is a miss
    return true;
  } catch (const Error&) {
    return false;
  }
}

void write_file_atomic(const std::string& path, const std::string& content) {
  try {
    homesight::write_file_atomic(path, content);
  } catch (const Error& e) {
    throw internal_error(e.message());  // "cannot write PATH: No space left on device"
  }
}

bool read_file(const std::string& path, std::string& content) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) return false;
  in.seekg(0, std::ios::beg);
  content.resize(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(content.data(), size)) return false;
  return true;
}

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)), temp_(temp_path_for(path_)) {
  make_parent(path_);
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw internal_error("cannot write " + path_ + ": " + std::strerror(errno));
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!committed_) {
    out_.close();
    std::remove(temp_.c_str());
  }
}

void AtomicFileWriter::commit() {
  errno = 0;
  out_.close();
  if (!out_) {
    // A stream says only that it failed; errno still holds why (ENOSPC) when a write(2) did.
    const int err = errno;
    std::remove(temp_.c_str());
    committed_ = true;  // nothing left to discard
    throw internal_error("cannot write " + path_ + ": " + (err ? std::strerror(err) : "the write failed"));
  }
  committed_ = true;
  try {
    commit_temp_file(temp_, path_);
  } catch (const Error& e) {
    throw internal_error(e.message());
  }
}

}  // namespace homesight::exec
