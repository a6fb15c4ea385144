// A private Xvfb server and child processes for the window tests: the window runs in a child
// (the test binary again, filtered to one test case) so a crash or hang in Qt/GLX cannot take
// the test binary down, and no window appears on the developer's desktop. runCaseUnderXvfb does
// all of it; the pieces (findInPath, spawn, waitFor, Xvfb) are here for other uses.
#pragma once

#include <doctest/doctest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace hanim::test {

inline std::string findInPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string entries = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= entries.size()) {
    const std::size_t end = std::min(entries.find(':', start), entries.size());
    const std::filesystem::path candidate =
        std::filesystem::path(entries.substr(start, end - start)) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return {};
}

// posix_spawn rather than fork: this process may already run OSMesa's worker threads.
inline pid_t spawn(const std::vector<std::string>& args, const std::vector<std::string>& extraEnv,
                   posix_spawn_file_actions_t* actions = nullptr) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> envStrings(extraEnv);
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    bool overridden = false;
    for (const std::string& extra : extraEnv)
      overridden |= entry.compare(0, extra.find('=') + 1, extra, 0, extra.find('=') + 1) == 0;
    if (!overridden) envStrings.push_back(entry);
  }
  std::vector<char*> envp;
  for (std::string& e : envStrings) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], actions, nullptr, argv.data(), envp.data()) != 0) return -1;
  return pid;
}

// Waits up to `timeout` for `pid`; kills it (that pid only) when it overruns. Returns the exit
// status as waitpid gives it, or -1 on timeout.
inline int waitFor(pid_t pid, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

// A private X server on the first free display number (Xvfb picks it and reports it through
// -displayfd once it accepts connections).
struct Xvfb {
  pid_t pid = -1;
  std::string display;

  bool start(const std::string& binary) {
    int fds[2];
    if (::pipe(fds) != 0) return false;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    pid = spawn({binary, "-displayfd", std::to_string(fds[1]), "-screen", "0", "1024x768x24",
                 "-nolisten", "tcp"},
                {}, &actions);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    std::string number;
    pollfd pfd{fds[0], POLLIN, 0};
    char c = 0;
    while (pid > 0 && ::poll(&pfd, 1, 10000) > 0 && ::read(fds[0], &c, 1) == 1 && c != '\n')
      number += c;
    ::close(fds[0]);
    if (number.empty()) return false;
    display = ":" + number;
    return true;
  }
  ~Xvfb() {
    if (pid <= 0) return;
    ::kill(pid, SIGTERM);
    if (waitFor(pid, std::chrono::seconds(5)) == -1) MESSAGE("Xvfb had to be killed");
  }
};

// Runs this test binary again as `--test-case=<testCase>` on a private Xvfb, with `env` added to
// its environment (the child case sees it and does the window work), and waits for it. The
// child must exit on its own within `timeout`: a hang (killed) or a crash fails the calling test
// (REQUIRE). Returns the child's exit code, or nullopt with a message when Xvfb is not
// installed (the caller then skips).
inline std::optional<int> runCaseUnderXvfb(
    const std::string& testCase, const std::vector<std::string>& env,
    std::chrono::seconds timeout = std::chrono::seconds(60)) {
  // doctest splits --test-case at commas: such a name would match no case and "pass".
  REQUIRE_MESSAGE(testCase.find(',') == std::string::npos, "no commas in a child test case name");
  const std::string xvfbBinary = findInPath("Xvfb");
  if (xvfbBinary.empty()) {
    MESSAGE("Xvfb is not installed (scripts/setup installs it): window test skipped");
    return std::nullopt;
  }
  Xvfb xvfb;
  REQUIRE_MESSAGE(xvfb.start(xvfbBinary), "Xvfb did not report a display number");
  std::vector<std::string> childEnv = env;
  childEnv.push_back("DISPLAY=" + xvfb.display);
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const pid_t child = spawn({self, "--test-case=" + testCase, "--no-version"}, childEnv);
  REQUIRE(child > 0);
  const int status = waitFor(child, timeout);
  REQUIRE_MESSAGE(status != -1, "the window process hung and was killed");
  REQUIRE_MESSAGE(WIFEXITED(status), "the window process died from signal ", WTERMSIG(status));
  return WEXITSTATUS(status);
}

}  // namespace hanim::test
