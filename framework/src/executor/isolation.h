#pragma once
// Fault isolation (docs/reliability.md): what a worker process running the pipeline shares with the
// supervisor that forked it (`homesight run --isolate`, framework/src/cli/isolate.cpp). The board
// lives in memory both processes map (MAP_SHARED, made before the fork): each executor thread
// says which sample it evaluates, in which node, since when; a crash handler says which thread
// died. The supervisor reads it to know what a crash or a hang cost, and restarts the worker with
// that sample skipped — the cache gives the restarted worker back everything already computed.
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

namespace homesight {

enum class PassKind : std::int32_t { Fit = 0, Run = 1 };

struct WorkerSlot {
  std::atomic<std::int64_t> sample{-1};   // index in its pass's source; -1: idle
  std::atomic<std::int32_t> pass{0};      // a PassKind
  std::atomic<std::int64_t> since_ns{0};  // CLOCK_MONOTONIC when the sample started
  // Best effort (written without a lock; only read for messages), always NUL-terminated.
  char sample_id[160] = {};
  char node[96] = {};
};

constexpr int kMaxWorkerSlots = 64;

struct WorkerBoard {
  std::atomic<std::int32_t> crashed_slot{-1};  // the slot of the thread a fatal signal hit
  std::atomic<std::int32_t> crash_signal{0};
  WorkerSlot slots[kMaxWorkerSlots];
  void clear();
};

// A sample the supervisor took out of the run: in errors.json with this node and reason.
struct SkippedSample {
  PassKind pass = PassKind::Run;
  std::size_t index = 0;
  std::string sample, node, reason;
};

struct Isolation {
  WorkerBoard* board = nullptr;  // null: not supervised (only `skipped` applies)
  std::vector<SkippedSample> skipped;
  const SkippedSample* find(PassKind pass, std::size_t index) const;
};

namespace isolation {
std::int64_t now_ns();  // CLOCK_MONOTONIC, the clock both processes compare
// The calling thread's slot, which the crash handler reports (null: none).
void set_thread_slot(std::int32_t slot);
// In the worker: on SIGSEGV, SIGBUS, SIGFPE, SIGILL or SIGABRT write the thread's slot to the
// board, then die of the same signal (an alternate stack per thread covers stack overflows).
void install_crash_handler(WorkerBoard* board);
// Each thread that may crash needs its own alternate signal stack; call on thread start.
void ensure_thread_altstack();
void copy_text(char* dst, std::size_t size, const std::string& text);
}  // namespace isolation

}  // namespace homesight
