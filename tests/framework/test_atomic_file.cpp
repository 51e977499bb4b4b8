// The one atomic writer (homesight/atomic_file.h): a file is there complete or not at all, and a
// failed write names the file and the OS's reason. A full disk is played by RLIMIT_FSIZE (writes
// past it fail with EFBIG, "File too large"), which needs no privileges.
#include "homesight/atomic_file.h"

#include <sys/resource.h>

#include <csignal>
#include <filesystem>

#include "homesight/error.h"
#include "test_support.h"

using namespace homesight;
namespace fs = std::filesystem;

namespace {

// While it lives, files cannot grow past `bytes` (as on a nearly full disk).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &old_);
    previous_ = std::signal(SIGXFSZ, SIG_IGN);  // the write fails with EFBIG instead of killing us
    rlimit lim = old_;
    lim.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &lim);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, previous_);
  }

 private:
  rlimit old_{};
  void (*previous_)(int) = nullptr;
};

std::size_t files_in(const std::string& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace

TEST_CASE("write_file_atomic writes the bytes, leaves no temporary file and replaces the old file") {
  test::TempDir tmp;
  const std::string path = tmp / "sub/out.json";
  write_file_atomic(path, std::string("first"));
  write_file_atomic(path, std::string("second"));
  CHECK(test::read_file(path) == "second");
  CHECK(files_in(tmp / "sub") == 1);
  const std::string temp = temp_path_beside(path);
  CHECK(fs::path(temp).parent_path() == fs::path(path).parent_path());
  CHECK(fs::path(temp).extension() == ".json");  // encoders that choose by extension still do
  CHECK(temp != temp_path_beside(path));
}

TEST_CASE("a write that fails part-way (a full disk) is an Error with the OS's reason, and leaves nothing") {
  test::TempDir tmp;
  const std::string path = tmp / "big.bin";
  write_file_atomic(path, std::string("the old content"));
  const std::string big(1 << 20, 'x');
  std::string message;
  {
    FileSizeLimit limit(64 * 1024);
    try {
      write_file_atomic(path, big);
    } catch (const Error& e) {
      CHECK(e.category() == ErrorCategory::Data);
      message = e.message();
    }
  }
  INFO(message);
  CHECK(message.find("cannot write " + path) == 0);
  CHECK(message.find("File too large") != std::string::npos);  // strerror(EFBIG)
  CHECK(test::read_file(path) == "the old content");           // the old file is untouched
  CHECK(files_in(tmp.path()) == 1);                            // and no temporary file is left
}

TEST_CASE("a writer callback that fails or writes nothing fails the write, naming the target") {
  test::TempDir tmp;
  const std::string path = tmp / "x.png";
  auto message_of = [&](const std::function<void(const std::string&)>& write) {
    try {
      write_file_atomic(path, write);
    } catch (const Error& e) {
      return e.message();
    }
    return std::string();
  };
  CHECK(message_of([](const std::string&) {}).find("the writer produced no file") != std::string::npos);
  const std::string m = message_of([](const std::string& temp) { throw data_error("encoder failed on " + temp); });
  CHECK(m == "encoder failed on " + path);  // the temporary name is not what the user knows
  CHECK(message_of([](const std::string&) { throw std::runtime_error("boom"); }) == "cannot write " + path + ": boom");
  CHECK_FALSE(fs::exists(path));
  CHECK(files_in(tmp.path()) == 0);
  // A directory where the file should go: the rename's reason.
  fs::create_directories(tmp / "d/x.json/inside");
  try {
    write_file_atomic(tmp / "d/x.json", std::string("1"));
    FAIL("wrote over a directory");
  } catch (const Error& e) {
    CHECK(e.message().find("cannot write " + (tmp / "d/x.json") + ": ") == 0);
    CHECK(e.message().find("directory") != std::string::npos);
  }
  CHECK(files_in(tmp / "d") == 1);
}
