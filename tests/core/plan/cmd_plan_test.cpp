// `mountwise plan` end to end through the real binary (mw_core_tests depends on it: always built).
#include "tests/core/plan/plan_fixtures.h"

#include "core/io/file_io.h"

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace mw;
using namespace mw::test;

namespace {

std::string binary() { return MW_MOUNTWISE; }

int run(const std::string& args, std::string& err) {
  const std::string errFile = "/tmp/mw_cmd_plan_err_" + std::to_string(::getpid());
  int rc = std::system((binary() + " " + args + " > /dev/null 2> " + errFile).c_str());
  std::ifstream f(errFile);
  std::stringstream ss;
  ss << f.rdbuf();
  err = ss.str();
  ::unlink(errFile.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

} // namespace

TEST_CASE("mountwise plan: a scrambled design in, a valid one out; an interlocked layout named", "[plan]") {
  INFO("the binary: " << binary());
  REQUIRE(exists(binary()));
  const std::string tmp = "/tmp/mw_cmd_plan_" + std::to_string(::getpid());
  std::string err;

  // A hand-made layout without paths, in the wrong order.
  Device d = deviceFromJson(kSmallBox);
  REQUIRE(writeFileAtomic(tmp + "_dev.json", json::write(deviceToJson(d))).isOk());
  REQUIRE(writeFileAtomic(tmp + "_in.json", R"({"format": "design/1", "device": "small", "placements": [
      {"id": "cell", "position": [40, 40, 23], "rotation": [[1,0,0],[0,1,0],[0,0,1]]},
      {"id": "board", "position": [40, 40, 12], "rotation": [[1,0,0],[0,1,0],[0,0,1]]}]})")
              .isOk());
  CHECK(run("plan " + tmp + "_dev.json " + tmp + "_in.json -o " + tmp + "_out.json", err) == 0);
  INFO(err);
  CHECK(err.find("built the missing mount of board") != std::string::npos);
  auto out = readDesignFile(tmp + "_out.json", d);
  REQUIRE(out.isOk());
  CHECK(out->placements.front().component == 0);
  CHECK(checkDesign(d, *out).valid());
  expectSharedValid(d, *out, "cli");

  // No plan: exit 1, the blocked parts named, a best-effort design written.
  Device di = deviceFromJson(kInterlocked);
  REQUIRE(writeFileAtomic(tmp + "_idev.json", json::write(deviceToJson(di))).isOk());
  REQUIRE(
      writeFileAtomic(tmp + "_iin.json", json::write(designToJson(originLayout(di, {0, 1, 2}), di))).isOk());
  CHECK(run("plan " + tmp + "_idev.json " + tmp + "_iin.json -o " + tmp + "_iout.json", err) == 1);
  CHECK(err.find("hook: its least-blocked approach") != std::string::npos);
  CHECK(err.find("is blocked by block") != std::string::npos);
  CHECK(exists(tmp + "_iout.json"));

  // Bad input: exit 2, nothing written.
  CHECK(run("plan " + tmp + "_idev.json " + tmp + "_iin.json", err) == 2);
  CHECK(err.find("-o") != std::string::npos);
  CHECK(run("plan " + tmp + "_dev.json " + tmp + "_iin.json -o " + tmp + "_bad.json", err) == 2);
  CHECK_FALSE(exists(tmp + "_bad.json"));
  for (const char* f : {"_dev.json", "_in.json", "_out.json", "_idev.json", "_iin.json", "_iout.json"})
    ::unlink((tmp + f).c_str());
}
