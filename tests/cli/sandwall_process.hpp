// The sandwall executable run from the command-line tests: to the end with its output
// collected, or started in the background to be signalled and waited for.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace sandwall::testing {

struct Outcome {
  int status;          // exit status, or −1 if it did not exit normally
  std::string output;  // stdout and stderr together
};

// `sandwall ARGS` through the shell (ARGS may quote), to the end.
inline Outcome run_sandwall(const std::string& args) {
  const std::string cmd = std::string(SANDWALL_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 512> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int raw = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out};
}

// `sandwall ARGS…` started without a shell; returns its pid.
inline pid_t start_sandwall(std::vector<std::string> args) {
  args.insert(args.begin(), SANDWALL_BINARY);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    execv(SANDWALL_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

// Whether a started process is still running; one that has ended is left to wait_exit.
inline bool running(pid_t pid) {
  siginfo_t info{};
  return waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == 0;
}

// Waits until the started process has written `path`; false if it ended first. No deadline
// of its own (ctest's is the one): a loaded machine makes the run slower, not different.
inline bool wait_for_file(const std::string& path, pid_t pid) {
  while (!std::filesystem::exists(path)) {
    if (!running(pid)) return std::filesystem::exists(path);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return true;
}

// The exit status of a started process, or −signal if a signal ended it.
inline int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

}  // namespace sandwall::testing
