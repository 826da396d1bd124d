// Times a full checkDesign (core/check/checker.h) on a 30-component device. Target: < 5 ms.
//
//   check_bench [device.json [design.json]] [--repeats N]
//
// Without a device, one is generated: ../shared/tools/gen_device.py random --n 30 --fill 0.35
// --seed 1. Without a design, the design is realizeDesign(initialState(device)): every part at the
// inner volume's centre, so nearly every pair overlaps, which is the full check work (every pair
// test, every insertion sweep, every mount). A design file times the same on a real layout.
#include "core/check/checker.h"
#include "core/io/device_io.h"
#include "core/io/json.h"
#include "core/model/design.h"
#include "core/model/device.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

using namespace mw;

namespace {

double cpuMs() { // thread CPU time: the machine is shared
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * double(ts.tv_sec) + 1e-6 * double(ts.tv_nsec);
}

double wallMs() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return 1e3 * double(ts.tv_sec) + 1e-6 * double(ts.tv_nsec);
}

Result<Device> generatedDevice(std::string& source) {
  source = std::string(MW_SHARED_DIR) + "/tools/gen_device.py random --n 30 --fill 0.35 --seed 1";
  const std::string cmd = "python3 " + source + " 2>/dev/null";
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return Status::error(ErrorKind::Io, "cannot run " + cmd);
  std::string text;
  char buf[4096];
  for (size_t got; (got = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, got);
  if (pclose(f) != 0 || text.empty()) return Status::error(ErrorKind::Io, "gen_device.py failed: " + cmd);
  auto root = json::parse(text);
  if (!root) return root.status();
  return parseDevice(root.value());
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
  int repeats = 21;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
      repeats = std::max(1, std::atoi(argv[++i]));
    else
      files.push_back(argv[i]);
  }
  std::string source = files.empty() ? "" : files[0];
  auto device = files.empty() ? generatedDevice(source) : readDeviceFile(files[0]);
  if (!device) {
    std::fprintf(stderr, "check_bench: %s\n", device.message().c_str());
    return 2;
  }
  Design design;
  std::string designSource = "realizeDesign(initialState(device))";
  if (files.size() > 1) {
    auto d = readDesignFile(files[1], *device);
    if (!d) {
      std::fprintf(stderr, "check_bench: %s\n", d.message().c_str());
      return 2;
    }
    design = std::move(d).value();
    designSource = files[1];
  } else {
    design = realizeDesign(*device, initialState(*device));
  }

  CheckReport report = checkDesign(*device, design); // warm-up, and the verdict to print
  std::vector<double> cpu, wall;
  for (int r = 0; r < repeats; ++r) {
    const double c0 = cpuMs(), w0 = wallMs();
    CheckReport rep = checkDesign(*device, design);
    cpu.push_back(cpuMs() - c0);
    wall.push_back(wallMs() - w0);
    if (rep.issues.size() != report.issues.size()) {
      std::fprintf(stderr, "check_bench: checkDesign is not deterministic\n");
      return 1;
    }
  }
  std::printf("check_bench: device %s (%zu components)\n", source.c_str(), device->components.size());
  std::printf("  design: %s, %zu issues, valid %s\n", designSource.c_str(), report.issues.size(),
              report.valid() ? "yes" : "no");
  std::printf(
      "  checkDesign: median %.3f ms CPU (%.3f ms wall), min %.3f ms, over %d repeats; target < 5 ms\n",
      median(cpu), median(wall), *std::min_element(cpu.begin(), cpu.end()), repeats);
  return 0;
}
