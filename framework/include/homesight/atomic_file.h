#pragma once
// Writing a file so that it is there complete or not at all: the content goes to a temporary
// name beside the target (same directory, so the rename is atomic), is flushed to the disk
// (fsync), and is renamed over the target; the directory is synced too, so that the rename
// survives a power cut. Every file a run, a node or the cache writes goes through here.
#include <cstddef>
#include <functional>
#include <string>

namespace homesight {

// A temporary name beside `path`, unique across threads and processes, that keeps `path`'s
// extension last (OpenCV and PCL pick their encoder by it): "DIR/.STEM.tmpPID-N.EXT".
std::string temp_path_beside(const std::string& path);

// Creates `path`'s parent directories, calls `write` with the temporary name to fill it, then
// syncs and renames it over `path`. Throws a data Error "cannot write PATH: REASON" naming the OS's
// reason (strerror: "No space left on device") when a step fails, after removing the temporary
// file; an Error `write` throws passes through (the temporary file removed too). A `write` that
// reports no error but leaves no file is a failure too.
// `sync = false` skips the fsyncs, for files that check themselves when read (the cache's sealed
// entries: a torn one is a miss), where a sync per entry would cost more than it saves.
void write_file_atomic(const std::string& path, const std::function<void(const std::string& temp)>& write,
                       bool sync = true);
void write_file_atomic(const std::string& path, const std::string& bytes, bool sync = true);

// The second half of write_file_atomic, for a temporary file filled some other way (a stream
// written line by line): syncs `temp`, renames it over `path` and syncs the directory; removes
// `temp` and throws the data Error on failure.
void commit_temp_file(const std::string& temp, const std::string& path, bool sync = true);

// Writes all of `bytes` to `file` (created or truncated), checking every write(2) and close(2):
// a full disk is an Error naming `file` and the OS's reason, never a short file. For `write`
// callbacks of write_file_atomic.
void write_bytes(const std::string& file, const void* bytes, std::size_t size);
inline void write_bytes(const std::string& file, const std::string& bytes) {
  write_bytes(file, bytes.data(), bytes.size());
}

}  // namespace homesight
