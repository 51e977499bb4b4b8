#include "homesight/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "homesight/error.h"

namespace fs = std::filesystem;

namespace homesight {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw data_error("cannot write " + path + ": " + why);
}

std::string os_reason(int err) { return std::strerror(err); }

// fsync(2) on `file` (a regular file or a directory). Returns 0 or the errno.
int sync_path(const std::string& file, bool directory) {
  const int fd = ::open(file.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) return errno;
  int err = 0;
  // A file system that cannot sync a directory (EINVAL) has nothing to sync.
  if (::fsync(fd) != 0 && !(directory && errno == EINVAL)) err = errno;
  ::close(fd);
  return err;
}

}  // namespace

std::string temp_path_beside(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  const fs::path target(path);
  return (target.parent_path() / ("." + target.stem().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                                  std::to_string(counter.fetch_add(1)) + target.extension().string()))
      .string();
}

void write_bytes(const std::string& file, const void* bytes, std::size_t size) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail(file, os_reason(errno));
  const char* p = static_cast<const char*>(bytes);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      fail(file, os_reason(err));
    }
    p += n, size -= std::size_t(n);
  }
  if (::close(fd) != 0) fail(file, os_reason(errno));
}

void write_file_atomic(const std::string& path, const std::function<void(const std::string& temp)>& write, bool sync) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) fail(path, "cannot create directory " + target.parent_path().string() + ": " + ec.message());
  }
  const std::string temp = temp_path_beside(path);
  auto discard = [&] {
    std::error_code ignore;
    fs::remove(temp, ignore);
  };
  try {
    write(temp);
  } catch (const Error& e) {
    discard();
    // An Error about the temporary file names the target instead: that is the file the user knows.
    std::string message = e.message();
    for (std::size_t at; (at = message.find(temp)) != std::string::npos;) message.replace(at, temp.size(), path);
    if (message == e.message()) throw;
    throw Error(e.category(), message)
        .node(e.node())
        .port(e.port())
        .param(e.param())
        .sample(e.sample())
        .at(e.location());
  } catch (const std::exception& e) {
    discard();
    fail(path, e.what());
  }
  commit_temp_file(temp, path, sync);
}

void commit_temp_file(const std::string& temp, const std::string& path, bool sync) {
  const fs::path target(path);
  auto discard = [&] {
    std::error_code ignore;
    fs::remove(temp, ignore);
  };
  struct stat st {};
  if (::stat(temp.c_str(), &st) != 0) {
    const int err = errno;
    discard();
    fail(path, err == ENOENT ? "the writer produced no file" : os_reason(err));
  }
  // Data a write(2) accepted can still fail to reach the disk: fsync reports that (EIO, ENOSPC
  // on file systems that allocate late), before the rename makes the file look complete.
  if (const int err = sync ? sync_path(temp, false) : 0) {
    discard();
    fail(path, os_reason(err));
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    discard();
    fail(path, os_reason(err));
  }
  if (!sync) return;
  if (const int err = sync_path(target.has_parent_path() ? target.parent_path().string() : ".", true))
    fail(path, "renamed, but syncing its directory failed: " + os_reason(err));
}

void write_file_atomic(const std::string& path, const std::string& bytes, bool sync) {
  write_file_atomic(
      path, [&](const std::string& temp) { write_bytes(temp, bytes); }, sync);
}

}  // namespace homesight
