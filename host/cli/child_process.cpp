#include "cli/child_process.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace rtplan::host {

std::string ChildEnd::describe() const {
  if (signal == 0) return "exit code " + std::to_string(exit_code);
  return "signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
}

ChildEnd run_in_child(const std::function<int()>& body, const std::atomic<bool>& stop, std::unique_lock<std::mutex>* busy) {
  std::fflush(nullptr);  // what the parent buffered is not written twice
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a process for the run: ") + std::strerror(errno));
  if (pid == 0) {
    int code = 1;
    try {
      code = body();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rtplan: %s\n", e.what());
    }
    std::fflush(nullptr);
    _exit(code);
  }
  // The child has its own copy of everything now: the other threads may go on.
  if (busy != nullptr) busy->unlock();
  bool told = false;
  int status = 0;
  int wait_error = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) {
      wait_error = errno;
      break;
    }
    if (stop.load() && !told) {
      kill(pid, SIGTERM);
      told = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (busy != nullptr) busy->lock();
  if (wait_error != 0) throw std::runtime_error(std::string("waiting for the run's process: ") + std::strerror(wait_error));
  ChildEnd end;
  if (WIFEXITED(status)) end.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status)) end.signal = WTERMSIG(status);
  return end;
}

}  // namespace rtplan::host
