#include "core/io/file_io.h"

#include <catch2/catch.hpp>
#include <csignal>
#include <cstdlib>
#include <dirent.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

using namespace mw;

namespace {
std::string tempDir() {
  char tmpl[] = "/tmp/mw_file_io_XXXXXX";
  char* d = ::mkdtemp(tmpl);
  REQUIRE(d != nullptr);
  return d;
}
int countEntries(const std::string& dir) {
  int n = 0;
  DIR* d = ::opendir(dir.c_str());
  while (auto* e = ::readdir(d))
    if (e->d_name[0] != '.') ++n;
  ::closedir(d);
  return n;
}
} // namespace

TEST_CASE("readFile names the path and the reason", "[io]") {
  auto r = readFile("/nonexistent/dir/file.json");
  REQUIRE(!r.isOk());
  REQUIRE_THAT(r.message(), Catch::Contains("/nonexistent/dir/file.json") && Catch::Contains("No such file"));
  auto d = readFile("/tmp");
  REQUIRE(!d.isOk());
  REQUIRE_THAT(d.message(), Catch::Contains("is a directory"));
}

TEST_CASE("writeFileAtomic replaces the file and leaves no temporary", "[io]") {
  std::string dir = tempDir();
  std::string p = dir + "/a.json";
  REQUIRE(writeFileAtomic(p, "first").isOk());
  REQUIRE(*readFile(p) == "first");
  REQUIRE(writeFileAtomic(p, "second, longer").isOk());
  REQUIRE(*readFile(p) == "second, longer");
  REQUIRE(countEntries(dir) == 1);
  ReadFileOptions small;
  small.maxBytes = 4;
  auto big = readFile(p, small);
  REQUIRE(!big.isOk());
  REQUIRE_THAT(big.message(), Catch::Contains("refused"));
  auto bad = writeFileAtomic(dir + "/missing/sub/x.json", "x");
  REQUIRE(!bad.isOk());
  ::unlink(p.c_str());
  ::rmdir(dir.c_str());
}

TEST_CASE("killing a process in the middle of saves never leaves a torn file", "[io][crash]") {
  const std::string dir = tempDir();
  const std::string path = dir + "/project.mwproj";
  // Each version is a big file whose every byte tells which version it is: a torn file shows up
  // as a mix of two versions or as a short file.
  const size_t size = 4u * 1024 * 1024;
  REQUIRE(writeFileAtomic(path, std::string(size, 'a')).isOk());
  for (int round = 0; round < 12; ++round) {
    pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      for (int v = 0;; ++v) (void)writeFileAtomic(path, std::string(size, char('a' + v % 26)));
    }
    ::usleep(useconds_t(3000 + 7919 * round % 40000)); // kill it at a different moment each round
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    auto text = readFile(path);
    REQUIRE(text.isOk());
    REQUIRE(text->size() == size);
    const char first = (*text)[0];
    REQUIRE(text->find_first_not_of(first) == std::string::npos);
  }
  // Killed writers may have left temporaries; the next save removes them all.
  auto again = readFile(path);
  REQUIRE(again.isOk());
  REQUIRE(writeFileAtomic(path, "after").isOk());
  REQUIRE(countEntries(dir) == 1);
  std::string cmd = "rm -rf " + dir;
  REQUIRE(std::system(cmd.c_str()) == 0);
}

TEST_CASE("a save removes temporaries of dead writers only", "[io][crash]") {
  const std::string dir = tempDir();
  const std::string path = dir + "/p.design.json";
  pid_t dead = ::fork();
  REQUIRE(dead >= 0);
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const std::string deadTmp = path + ".tmp-" + std::to_string(dead) + "-3";
  const std::string liveTmp = path + ".tmp-" + std::to_string(::getppid()) + "-0"; // alive: our parent
  const std::string otherName = dir + "/q.design.json.tmp-" + std::to_string(dead);
  const std::string notOurs = path + ".tmp-notapid";
  for (const auto& f : {deadTmp, liveTmp, otherName, notOurs}) REQUIRE(writeFileAtomic(f, "x").isOk());
  REQUIRE(countEntries(dir) == 4);
  REQUIRE(writeFileAtomic(path, "project").isOk());
  CHECK(::access(deadTmp.c_str(), F_OK) != 0);
  CHECK(::access(liveTmp.c_str(), F_OK) == 0);
  CHECK(::access(otherName.c_str(), F_OK) == 0); // another file's temporary
  CHECK(::access(notOurs.c_str(), F_OK) == 0);
  CHECK(countEntries(dir) == 4);
  std::string cmd = "rm -rf " + dir;
  REQUIRE(std::system(cmd.c_str()) == 0);
}
