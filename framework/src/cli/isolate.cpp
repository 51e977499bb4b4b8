#include "isolate.h"

#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <optional>
#include <string>
#include <cstring>
#include <iostream>
#include <new>
#include <sstream>
#include <thread>

#include "cli.h"
#include "homesight/error.h"

namespace homesight::cli {

namespace {

std::string signal_name(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
}

std::string seconds_text(double s) {
  std::ostringstream os;
  os << s;
  return os.str();
}

// The board in memory the worker's threads write and this process reads.
WorkerBoard* map_board() {
  void* mem = mmap(nullptr, sizeof(WorkerBoard), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (mem == MAP_FAILED)
    throw internal_error(std::string("--isolate: cannot map the worker board: ") + std::strerror(errno));
  return new (mem) WorkerBoard();
}

SkippedSample from_slot(const WorkerSlot& slot, std::string reason) {
  SkippedSample s;
  s.pass = PassKind(slot.pass.load());
  s.index = std::size_t(slot.sample.load());
  s.sample.assign(slot.sample_id, strnlen(slot.sample_id, sizeof slot.sample_id));
  s.node.assign(slot.node, strnlen(slot.node, sizeof slot.node));
  s.reason = std::move(reason);
  return s;
}

[[noreturn]] void run_worker(const std::function<int(const Isolation&)>& worker, const Isolation& isolation) {
  signal(SIGINT, SIG_DFL);  // the worker stops on Ctrl-C as an unsupervised run does
  isolation::install_crash_handler(isolation.board);
  int code = kExitFailure;
  try {
    code = worker(isolation);
  } catch (...) {
    code = report_exception(std::current_exception());
  }
  std::cout.flush();
  std::cerr.flush();
  _exit(code);  // not exit(): the supervisor's objects are this process's too, and it owns them
}

}  // namespace

int supervise(const SuperviseOptions& options, const std::function<int(const Isolation&)>& worker) {
  Isolation isolation;
  isolation.board = map_board();
  // Ctrl-C reaches the worker too (one process group); it finishes what it can and exits, and
  // this process reports that exit.
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGINT, &ignore, &previous);
  const auto timeout_ns = std::int64_t(options.sample_timeout_s * 1e9);

  for (std::size_t attempt = 0;; ++attempt) {
    isolation.board->clear();
    std::cout.flush();
    std::cerr.flush();
    const pid_t pid = fork();
    if (pid < 0) throw internal_error(std::string("--isolate: cannot start a worker process: ") + std::strerror(errno));
    if (pid == 0) run_worker(worker, isolation);

    int status = 0;
    std::optional<SkippedSample> timed_out;
    for (;;) {
      const pid_t r = waitpid(pid, &status, WNOHANG);
      if (r == pid) break;
      if (r < 0 && errno != EINTR) throw internal_error(std::string("--isolate: waitpid: ") + std::strerror(errno));
      if (timeout_ns > 0 && !timed_out) {
        const std::int64_t now = isolation::now_ns();
        for (const auto& slot : isolation.board->slots) {
          const std::int64_t since = slot.since_ns.load();
          if (slot.sample.load() < 0 || now - since <= timeout_ns) continue;
          timed_out = from_slot(slot, "took longer than --sample-timeout " + seconds_text(options.sample_timeout_s) +
                                          " s; the worker was stopped and the sample skipped");
          kill(pid, SIGKILL);
          break;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (WIFEXITED(status)) {
      sigaction(SIGINT, &previous, nullptr);
      munmap(isolation.board, sizeof(WorkerBoard));
      return WEXITSTATUS(status);
    }

    // The worker died: find the sample that cost it.
    const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    std::vector<SkippedSample> lost;
    if (timed_out) {
      lost.push_back(*timed_out);
    } else {
      const int crashed = isolation.board->crashed_slot.load();
      const std::string why = "crashed the worker process (" + signal_name(sig) + "); --isolate skipped the sample";
      if (crashed >= 0 && crashed < kMaxWorkerSlots && isolation.board->slots[crashed].sample.load() >= 0) {
        lost.push_back(from_slot(isolation.board->slots[crashed], why));
      } else {
        // No handler ran (SIGKILL, e.g. by the kernel's OOM killer): every sample in flight is a suspect.
        for (const auto& slot : isolation.board->slots)
          if (slot.sample.load() >= 0)
            lost.push_back(from_slot(slot, why + " (it was in flight when the worker died)"));
      }
    }
    if (lost.empty())
      throw internal_error("--isolate: the worker process died (" + signal_name(sig) +
                           ") outside any sample (while fitting, loading or writing); nothing to skip");
    for (const auto& s : lost) {
      if (isolation.find(s.pass, s.index))
        throw internal_error("--isolate: sample '" + s.sample + "' was skipped and still stopped a worker");
      std::cerr << "homesight: sample '" << s.sample << "'" << (s.node.empty() ? "" : " in node '" + s.node + "'")
                << " " << s.reason << "; restarting the worker (what is cached is not computed again)\n";
      isolation.skipped.push_back(s);
    }
    if (attempt + 1 >= options.max_restarts)
      throw internal_error("--isolate: " + std::to_string(attempt + 1) + " workers died; giving up");
  }
}

}  // namespace homesight::cli
