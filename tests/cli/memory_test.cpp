// Reading the largest corpus file must peak below 20× its size in resident memory (issue 8): the
// whole `hanim info` process is measured (wait4's ru_maxrss), start-up and libraries included.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>

#include "tests/support/paths.h"

extern char** environ;

namespace fs = std::filesystem;

namespace {

// Peak RSS in bytes of `hanim info FILE` (output to /dev/null), or -1 when it did not run. An
// empty `file` runs `hanim --help`: the program's own footprint (with the viewer built, Coin,
// Qt and OSMesa alone take about 70 MB).
long peakRss(const fs::path& file) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  std::string cli = HANIM_CLI, verb = file.empty() ? "--help" : "info", path = file.string();
  char* argv[] = {cli.data(), verb.data(), file.empty() ? nullptr : path.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, cli.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  struct rusage usage {};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status)) return -1;
  return usage.ru_maxrss * 1024L;  // Linux reports kilobytes
}

}  // namespace

TEST_CASE("reading the largest corpus file peaks below 20x its size in RSS") {
  if (!hanim::test::haveShared()) return;
#if defined(__SANITIZE_ADDRESS__)
  MESSAGE("skipped: AddressSanitizer's shadow memory and quarantine make RSS meaningless");
  return;
#endif
  fs::path largest;
  std::uintmax_t size = 0;
  for (const auto& e :
       fs::recursive_directory_iterator(hanim::test::sharedDir() / "models" / "external")) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".x3d" && ext != ".wrl" && ext != ".x3dv")) continue;
    if (e.file_size() > size) size = e.file_size(), largest = e.path();
  }
  REQUIRE(size > 0);
  const long base = peakRss({});
  REQUIRE(base > 0);
  const long rss = peakRss(largest) - base;  // what reading the file adds
  REQUIRE(rss > 0);
  MESSAGE(largest.filename().string()
          << ": " << size << " bytes, peak RSS " << rss << " bytes above the program's " << base
          << " bytes = " << static_cast<double>(rss) / static_cast<double>(size) << "x");
  CHECK(static_cast<double>(rss) < 20.0 * static_cast<double>(size));
}
