// Devices for tests: small hand-written ones, and the benchmark copies under assets/devices/.
#pragma once

#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/io/json.h"
#include "core/model/design.h"
#include "test_common.h"

#include <catch2/catch.hpp>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <mutex>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace mw::test {

// Whether two search states are the same design: order, poses, approach angles and mount choices
// (determinism tests compare runs with this).
inline bool sameState(const DesignState& a, const DesignState& b) {
  if (a.order != b.order || a.components.size() != b.components.size()) return false;
  for (size_t c = 0; c < a.components.size(); ++c) {
    const auto &x = a.components[c], &y = b.components[c];
    if (x.position != y.position || x.rotation != y.rotation || x.alpha != y.alpha || x.beta != y.beta ||
        x.mountChoice != y.mountChoice)
      return false;
  }
  return true;
}

inline Device deviceFromJson(const std::string& text) {
  auto v = json::parse(text);
  REQUIRE(v.isOk());
  auto d = parseDevice(*v);
  if (!d) FAIL(d.message());
  return std::move(d).value();
}

inline Status deviceError(const std::string& text) {
  auto v = json::parse(text);
  if (!v) return v.status();
  auto d = parseDevice(*v);
  if (d) return Status::ok();
  return d.status();
}

inline Device assetDevice(const std::string& name) {
  auto d = readDeviceFile(assetPath("devices/" + name));
  if (!d) FAIL(d.message());
  return std::move(d).value();
}

inline Design assetDesign(const std::string& name, const Device& dev) {
  auto d = readDesignFile(assetPath("devices/" + name), dev);
  if (!d) FAIL(d.message());
  return std::move(d).value();
}

// One Python process gives the shared checker's verdicts for the whole test binary
// (tests/tools/verify_server.py runs verify_design.py's own main()): a fresh interpreter per verdict
// spent ~0.7 s importing numpy and scipy, about 2 of CI's minutes per run.
class SharedCheckerProcess {
public:
  static SharedCheckerProcess& instance() {
    static SharedCheckerProcess p;
    return p;
  }
  SharedCheckerProcess(const SharedCheckerProcess&) = delete;
  SharedCheckerProcess& operator=(const SharedCheckerProcess&) = delete;

  // The exit code of `verify_design.py device design`, or -2 when the checker process is gone.
  int verdict(const std::string& device, const std::string& design) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!start()) return -2;
    const std::string line = device + "\t" + design + "\n";
    if (std::fputs(line.c_str(), toChecker_) == EOF || std::fflush(toChecker_) != 0) return -2;
    char answer[32];
    if (std::fgets(answer, sizeof answer, fromChecker_) == nullptr) return -2;
    return std::atoi(answer);
  }

private:
  SharedCheckerProcess() = default;
  ~SharedCheckerProcess() {
    if (toChecker_ != nullptr) std::fclose(toChecker_); // EOF: the server's loop ends
    if (fromChecker_ != nullptr) std::fclose(fromChecker_);
    if (pid_ > 0) ::waitpid(pid_, nullptr, 0);
  }

  bool start() {
    if (toChecker_ != nullptr) return true;
    if (failed_) return false;
    failed_ = true;
    int toChild[2], fromChild[2];
    if (::pipe2(toChild, O_CLOEXEC) != 0) return false;
    if (::pipe2(fromChild, O_CLOEXEC) != 0) return false;
    std::signal(SIGPIPE, SIG_IGN); // a dead server is an answer of -2, not the end of the tests
    const std::string py = python(), server = sourcePath("tests/tools/verify_server.py"),
                      checker = sharedPath("tools/verify_design.py");
    pid_ = ::fork();
    if (pid_ < 0) return false;
    if (pid_ == 0) {
      ::dup2(toChild[0], 0);
      ::dup2(fromChild[1], 1);
      int devNull = ::open("/dev/null", O_WRONLY);
      if (devNull >= 0) ::dup2(devNull, 2);
      ::execlp(py.c_str(), py.c_str(), server.c_str(), checker.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(toChild[0]);
    ::close(fromChild[1]);
    toChecker_ = ::fdopen(toChild[1], "w");
    fromChecker_ = ::fdopen(fromChild[0], "r");
    failed_ = toChecker_ == nullptr || fromChecker_ == nullptr;
    return !failed_;
  }

  std::mutex mutex_;
  FILE* toChecker_ = nullptr;
  FILE* fromChecker_ = nullptr;
  pid_t pid_ = -1;
  bool failed_ = false;
};

// Exit code of ../shared/tools/verify_design.py on (d, g), or -1 when the shared checker is absent.
inline int sharedVerdict(const Device& d, const Design& g, const std::string& tag) {
  if (!haveShared()) return -1;
  std::string base = "/tmp/mw_plan_" + tag + "_" + std::to_string(::getpid());
  std::string dev = base + "_dev.json", des = base + "_des.json";
  REQUIRE(writeFileAtomic(dev, json::write(deviceToJson(d))).isOk());
  REQUIRE(writeFileAtomic(des, json::write(designToJson(g, d))).isOk());
  int rc = SharedCheckerProcess::instance().verdict(dev, des);
  if (std::getenv("MW_KEEP_TEST_FILES") == nullptr) {
    ::unlink(dev.c_str());
    ::unlink(des.c_str());
  }
  return rc;
}

// A 100 x 80 x 50 box open at the top, one board with two screws.
inline const char* kSmallBox = R"({
  "format": "device/1", "name": "small",
  "enclosure": {"hull": [[0,0,0],[100,0,0],[0,80,0],[100,80,0],[0,0,50],[100,0,50],[0,80,50],[100,80,50]],
                "wall_thickness": 2, "lids": [[0,0,1]]},
  "margin": 1,
  "components": [
    {"id": "board", "boxes": [{"min": [-20,-15,0], "max": [20,15,10]}],
     "fasteners": [{"head": [-17,-12,10], "dir": [0,0,-1], "length": 16, "radius": 1.5},
                   {"head": [17,12,10], "dir": [0,0,-1], "length": 16, "radius": 1.5}],
     "mount": true, "rotations": "z4"},
    {"id": "cell", "boxes": [{"min": [-10,-10,0], "max": [10,10,20]}], "mount": false, "rotations": "axis24"}
  ]})";

} // namespace mw::test
