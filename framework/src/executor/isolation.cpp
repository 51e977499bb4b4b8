#include "executor/isolation.h"

#include <signal.h>
#include <time.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace homesight {

void WorkerBoard::clear() {
  crashed_slot.store(-1);
  crash_signal.store(0);
  for (auto& s : slots) {
    s.sample.store(-1);
    s.pass.store(0);
    s.since_ns.store(0);
    s.sample_id[0] = '\0';
    s.node[0] = '\0';
  }
}

const SkippedSample* Isolation::find(PassKind pass, std::size_t index) const {
  for (const auto& s : skipped)
    if (s.pass == pass && s.index == index) return &s;
  return nullptr;
}

namespace isolation {
namespace {

WorkerBoard* g_board = nullptr;
thread_local std::int32_t t_slot = -1;

// A thread's alternate signal stack, released when the thread ends.
struct AltStack {
  std::unique_ptr<char[]> memory;
  ~AltStack() {
    if (!memory) return;
    stack_t off{};
    off.ss_flags = SS_DISABLE;
    sigaltstack(&off, nullptr);
  }
};
thread_local AltStack t_altstack;

const int kFatalSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

extern "C" void on_fatal_signal(int sig) {
  // Async-signal-safe only: two atomic stores, then the default action of the same signal.
  if (g_board && t_slot >= 0) {
    g_board->crashed_slot.store(t_slot);
    g_board->crash_signal.store(sig);
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

}  // namespace

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::int64_t(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

void set_thread_slot(std::int32_t slot) { t_slot = slot; }

void ensure_thread_altstack() {
  if (t_altstack.memory) return;
  const std::size_t size = 64 * 1024;
  t_altstack.memory.reset(new char[size]);
  stack_t ss{};
  ss.ss_sp = t_altstack.memory.get();
  ss.ss_size = size;
  sigaltstack(&ss, nullptr);
}

void install_crash_handler(WorkerBoard* board) {
  g_board = board;
  ensure_thread_altstack();
  struct sigaction sa {};
  sa.sa_handler = on_fatal_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_ONSTACK | SA_RESETHAND;
  for (int sig : kFatalSignals) sigaction(sig, &sa, nullptr);
}

void copy_text(char* dst, std::size_t size, const std::string& text) {
  const std::size_t n = std::min(size - 1, text.size());
  std::memcpy(dst, text.data(), n);
  dst[n] = '\0';
}

}  // namespace isolation
}  // namespace homesight
