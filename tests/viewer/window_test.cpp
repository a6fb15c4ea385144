// The window smoke test runs the SoQt viewer in a child process (this binary again, filtered to
// this test case) on a private Xvfb server, so a crash or hang in Qt/GLX cannot take the test
// binary down and no window appears on the developer's desktop.
#include "viewer/window.h"

#include <Inventor/SoDB.h>
#include <Inventor/nodes/SoComplexity.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSphere.h>
#include <doctest/doctest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "viewer/image_stats.h"
#include "viewer/png_file.h"

extern char** environ;

namespace hanim::viewer {
namespace {

constexpr const char* kChildVariable = "HANIM_VIEWER_WINDOW_CHILD";
constexpr const char* kCaseName = "the SoQt window shows a red sphere under Xvfb";
const Color kBackground{0.1f, 0.1f, 0.3f};

std::string findInPath(const std::string& program) {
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
pid_t spawn(const std::vector<std::string>& args, const std::vector<std::string>& extraEnv,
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
int waitFor(pid_t pid, std::chrono::milliseconds timeout) {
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

SoSeparator* redSphere() {
  auto* root = new SoSeparator;
  auto* complexity = new SoComplexity;
  complexity->value = 1.0f;
  auto* material = new SoMaterial;
  material->diffuseColor.setValue(1.0f, 0.0f, 0.0f);
  root->addChild(complexity);
  root->addChild(material);
  root->addChild(new SoSphere);
  return root;
}

// What the child process does: open the window, let it draw, write the screenshot, exit.
[[noreturn]] void runChild(const std::string& screenshot) {
  SoDB::init();  // nodes need it; SoQt::init repeats it harmlessly
  SoSeparator* root = redSphere();
  root->ref();
  WindowOptions options;
  options.width = 320;
  options.height = 240;
  options.background = kBackground;
  options.decorations = false;
  options.quitAfterMs = 1500;
  options.screenshotPath = screenshot;
  std::string error;
  const int code = runViewerWindow(root, options, &error);
  if (code != 0) std::fprintf(stderr, "window child: %s\n", error.c_str());
  std::fflush(stderr);
  std::_Exit(code);
}

}  // namespace

TEST_CASE("runViewerWindow refuses to start without a display instead of aborting") {
  if (std::getenv(kChildVariable)) return;
  // Run in a child too: a successful start would take this process's one SoQt::init.
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::unsetenv("DISPLAY");
    ::unsetenv("WAYLAND_DISPLAY");
    ::unsetenv("QT_QPA_PLATFORM");
    SoDB::init();
    auto* root = new SoSeparator;
    std::string error;
    const int code = runViewerWindow(root, WindowOptions{}, &error);
    std::_Exit(code == 1 && error.find("DISPLAY") != std::string::npos ? 0 : 2);
  }
  const int status = waitFor(pid, std::chrono::seconds(20));
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
}

TEST_CASE(kCaseName) {
  if (const char* screenshot = std::getenv(kChildVariable)) runChild(screenshot);

  const std::string xvfbBinary = findInPath("Xvfb");
  if (xvfbBinary.empty()) {
    MESSAGE("Xvfb is not installed (scripts/setup installs it): window test skipped");
    return;
  }
  Xvfb xvfb;
  REQUIRE_MESSAGE(xvfb.start(xvfbBinary), "Xvfb did not report a display number");

  const auto dir = std::filesystem::path(HANIM_BINARY_DIR) / "test_output" / "viewer";
  std::filesystem::create_directories(dir);
  const std::string screenshot = (dir / "window.png").string();
  std::filesystem::remove(screenshot);
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const pid_t child =
      spawn({self, std::string("--test-case=") + kCaseName, "--no-version"},
            {"DISPLAY=" + xvfb.display, std::string(kChildVariable) + "=" + screenshot});
  REQUIRE(child > 0);
  const int status = waitFor(child, std::chrono::seconds(60));
  REQUIRE_MESSAGE(status != -1, "the window process hung and was killed");
  REQUIRE_MESSAGE(WIFEXITED(status), "the window process died from signal ", WTERMSIG(status));
  REQUIRE(WEXITSTATUS(status) == 0);

  std::string error;
  const Image image = readPng(screenshot, &error);
  REQUIRE_MESSAGE(error.empty(), error);
  CHECK(image.width == 320);
  CHECK(image.height == 240);
  const double share = foregroundShare(image, kBackground);
  CHECK(share > 0.05);
  CHECK(share < 0.9);
  const Color mean = meanForegroundColor(image, kBackground);
  CHECK(mean.r > 2 * mean.g);
  CHECK(mean.r > 2 * mean.b);
  const PixelBox box = foregroundBox(image, kBackground);
  CHECK(std::abs(box.centerX() - 160.0) <= 3.0);
  CHECK(std::abs(box.centerY() - 120.0) <= 3.0);
}

}  // namespace hanim::viewer
