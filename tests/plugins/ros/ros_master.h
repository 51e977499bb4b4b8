#pragma once
// For the live tests: child processes that are always torn down (also when a check fails), and a
// roscore of the test's own on a free loopback port, so tests never touch a robot's master.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

namespace rostest {

// A program started with fork/exec; stdout and stderr go to `log`. The destructor stops it
// (SIGINT, then SIGKILL after a grace period) and reaps it.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& log) {
    pid_ = fork();
    if (pid_ == 0) {
      setpgid(0, 0);  // its own group: stopping it stops what it started (roscore's rosmaster, rosout)
      FILE* f = std::fopen(log.c_str(), "w");
      if (f) dup2(fileno(f), 1), dup2(fileno(f), 2);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execvp(args[0], args.data());
      _exit(127);
    }
  }
  ~Child() { stop(10.0); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  bool running() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      pid_ = -1;
      return false;
    }
    return true;
  }
  // SIGINT to the group, wait up to `grace` seconds, then SIGKILL. Returns the exit code (-1: killed).
  int stop(double grace) {
    if (!running()) return exit_code_;
    kill(-pid_, SIGINT);
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace);
    while (running() && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (running()) {
      kill(-pid_, SIGKILL);
      int status = 0;
      waitpid(pid_, &status, 0);
      pid_ = -1;
      exit_code_ = -1;
    }
    return exit_code_;
  }
  // Only the process itself (not its group): how a user's Ctrl-C reaches homesight.
  void signal(int sig) {
    if (pid_ > 0) kill(pid_, sig);
  }
  int exit_code() const { return exit_code_; }

 private:
  pid_t pid_ = -1;
  int exit_code_ = -1;
};

// A TCP port nobody listens on now (the kernel's choice for port 0).
inline int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  int port = 0;
  if (bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  close(fd);
  return port;
}

inline bool on_path(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

}  // namespace rostest
