#pragma once
// File-system helpers shared by the io readers and writers: turning a `path` parameter into a
// list of files, the identity the cache keys a sample on, and atomic writes.
#include <functional>
#include <string>
#include <vector>

namespace homesight::io::files {

// `path` may be a file (taken whatever its extension), a directory or a glob pattern (the files
// in it / matching it whose extension is in `exts`, e.g. ".pcd", case-insensitive). Returns the
// matches sorted by name; empty when nothing matched.
std::vector<std::string> expand(const std::string& path, const std::vector<std::string>& exts);

bool exists(const std::string& path);
// Why `path` cannot be read as a data file: "" when it is a regular file (symlinks followed),
// else "missing", "is a directory" or "is not a regular file (a FIFO, device or socket)". Readers
// check it before opening: a directory made PCL spin forever and a FIFO or /dev/zero blocks or
// never ends.
std::string not_a_regular_file(const std::string& path);
bool is_directory(const std::string& path);
std::string stem(const std::string& path);      // "a/b/x.pcd" -> "x"
std::string filename(const std::string& path);  // "a/b/x.pcd" -> "x.pcd"
std::string join(const std::string& dir, const std::string& name);

// What makes a file's content what it is, cheaply: absolute path, size and modification time.
// A missing file gives "<abs path>|missing" (the read will fail with a data error).
std::string identity(const std::string& path);

// A sample id made safe as a file name ('/' and other separators become '_').
std::string safe_name(const std::string& id);

// Writes `path` atomically (homesight/atomic_file.h): `write` fills a temp file beside it (given
// its name), which is synced and renamed over `path`, so nobody sees half a file. Creates the
// parent directory. On failure the temp file is removed and a data Error naming `path` and the
// OS's reason is thrown.
void write_atomic(const std::string& path, const std::function<void(const std::string& temp)>& write);
void write_atomic(const std::string& path, const std::vector<unsigned char>& bytes);

// The lines of a text file (without line ends); throws a data Error naming the file if it
// cannot be read.
std::vector<std::string> read_lines(const std::string& path);

// Whitespace-separated tokens of a line; '#' starts a comment.
std::vector<std::string> tokens(const std::string& line);
// Strict number parsing (the whole token must be a number).
bool parse_double(const std::string& token, double& out);
bool parse_int(const std::string& token, long long& out);

}  // namespace homesight::io::files
