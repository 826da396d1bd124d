// `mountwise plan DEVICE DESIGN -o DESIGN2`: keeps the layout of DESIGN (positions, rotations,
// mounts) and computes an assembly order and straight insertion paths (core/plan/planner.h).
//   exit 0: a plan was found and DESIGN2 passes the checker
//   exit 1: no plan in the searched class (the blocked parts are named on stderr), or the layout
//           itself is invalid; a best-effort DESIGN2 is written with "valid": false
//   exit 2: bad input; nothing written
// Placements may lack "path" (a hand-made layout): they are planned like the others.
// Options: --cone-angle DEG (60) and --cone-step DEG (5): the sampled cone around each lid;
// --no-arrangement, --no-grid: skip the fallback stages; --grid-step DEG (3); --quiet.
#include "app/cli_args.h"
#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/io/json.h"
#include "core/plan/planner.h"

#include <cstdio>

namespace mw::app {

namespace {

bool number(const Args& a, const char* name, double lo, double hi, double& out, std::string& err) {
  const std::string* v = a.get(name);
  if (!v) return true;
  if (!parseNumber(*v, out) || out < lo || out > hi) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: expected a number of degrees in [%g, %g], got '%s'", name, lo, hi,
                  v->c_str());
    err = buf;
    return false;
  }
  return true;
}

// The design file, with a [position, position] path filled in where a placement has none.
Result<Design> readLayout(const std::string& path, const Device& dev) {
  auto text = readFile(path, interchangeReadOptions());
  if (!text) return text.status();
  auto root = json::parse(*text);
  if (!root) return Status::badInput("'" + path + "': " + root.message());
  if (root->isObject()) {
    if (const json::Value* pl = root->find("placements"); pl && pl->isArray()) {
      json::Value copy = *pl;
      for (auto& q : copy.items())
        if (q.isObject() && !q.has("path"))
          if (const json::Value* pos = q.find("position")) {
            json::Value p = json::Value::array();
            p.push(*pos);
            p.push(*pos);
            q.set("path", std::move(p));
          }
      root->set("placements", std::move(copy));
    }
  }
  auto d = parseDesign(*root, dev);
  if (!d) return Status::badInput("'" + path + "': " + d.message());
  return d;
}

} // namespace

int cmdPlan(int argc, char** argv, int first) {
  Args a(argc, argv, first, {"-o", "--out", "--cone-angle", "--cone-step", "--grid-step"},
         {"--no-grid", "--no-arrangement", "--quiet"});
  if (!a.error.empty()) return badInput(a.error);
  if (a.positional.size() != 2) return badInput("plan needs DEVICE and DESIGN\n" + std::string(kUsage));
  const std::string* out = a.get("-o");
  if (!out) out = a.get("--out");
  if (!out) return badInput("plan needs -o DESIGN2 (where to write the planned design)");
  PlanOptions opt;
  std::string err;
  if (!number(a, "--cone-angle", 0, 180, opt.candidates.coneHalfAngleDeg, err) ||
      !number(a, "--cone-step", 0.5, 90, opt.candidates.coneStepDeg, err) ||
      !number(a, "--grid-step", 0.5, 45, opt.fineStepDeg, err))
    return badInput(err);
  opt.fineSearch = !a.has("--no-grid");
  opt.arrangement = !a.has("--no-arrangement");
  const bool quiet = a.has("--quiet");

  auto dev = loadDeviceForCommand(a.positional[0]);
  if (!dev) return badInput(dev.message());
  auto des = readLayout(a.positional[1], *dev);
  if (!des) return badInput(des.message());
  auto res = planAssembly(*dev, *des, opt);
  if (!res) return badInput("'" + a.positional[1] + "': " + res.message());
  const PlanResult& r = *res;

  for (const auto& n : r.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  Status w = writeDesignFile(*out, r.design, *dev);
  if (!w) return badInput(w.message());

  if (!r.found) {
    // Overlaps and mount faults of the layout itself make parts look blocked: say them first.
    size_t layoutIssues = 0;
    for (const auto& i : r.check.issues)
      if (i.kind != IssueKind::Insertion && i.kind != IssueKind::Fastener && i.kind != IssueKind::Path &&
          i.kind != IssueKind::Slide) {
        if (!layoutIssues++) std::fprintf(stderr, "error: the layout itself is invalid:\n");
        std::fprintf(stderr, "  %s\n", i.message.c_str());
      }
    std::fprintf(stderr, "error: %s\n", r.explanation.c_str());
    std::fprintf(stderr, "wrote a best-effort design with \"valid\": false to %s\n", out->c_str());
    return kExitInvalid;
  }
  if (!quiet) {
    std::printf("assembly order (%zu parts, %d candidate directions; sweeps: %d candidate, %d arrangement, "
                "%d grid; %.3f s):\n",
                r.steps.size(), r.candidateCount, r.sweeps, r.arrangementSweeps, r.fineSweeps, r.seconds);
    for (size_t i = 0; i < r.steps.size(); ++i)
      std::printf("  %2zu. %-16s approach %s  %s\n", i + 1,
                  dev->components[size_t(r.steps[i].component)].id.c_str(),
                  formatDirection(r.steps[i].direction).c_str(), r.steps[i].source.c_str());
  }
  if (!r.check.valid()) {
    // The order and paths are sound, but the layout breaks other rules (overlaps, mounts, ...).
    for (const auto& i : r.check.issues) std::fprintf(stderr, "%s\n", i.message.c_str());
    std::fprintf(stderr,
                 "error: a plan was found but the layout itself is invalid (%zu violation(s)); wrote %s with "
                 "\"valid\": false\n",
                 r.check.issues.size(), out->c_str());
    return kExitInvalid;
  }
  if (!quiet) std::printf("VALID: wrote %s\n", out->c_str());
  return kExitValid;
}

} // namespace mw::app
