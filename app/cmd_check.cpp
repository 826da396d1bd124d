// `mountwise check DEVICE DESIGN [--json] [--tol MM] [--strict]`: the same judgement as the GUI's
// red. Plain `check` is exactly the shared spec (rules 1-6); --strict is the maker-ready test
// (core/analysis/maker_ready.h): spec-valid, nothing rattles or falls, every screw can be driven.
#include "app/cli_args.h"
#include "core/analysis/center_of_mass.h"
#include "core/analysis/immobilization.h"
#include "core/analysis/maker_ready.h"
#include "core/analysis/tool_access.h"
#include "core/check/checker.h"
#include "core/io/device_io.h"
#include "core/io/json.h"

#include <cstdlib>

namespace mw::app {

int cmdCheck(int argc, char** argv, int first) {
  Args a(argc, argv, first, {"--tol", "--tool-access", "--tool-radius", "--tool-length"},
         {"--json", "--rattle", "--strict"});
  if (!a.error.empty()) return badInput(a.error);
  if (a.positional.size() != 2) return badInput("check needs DEVICE and DESIGN\n" + std::string(kUsage));
  auto dev = loadDeviceForCommand(a.positional[0]);
  if (!dev) return badInput(dev.message());
  auto des = readDesignFile(a.positional[1], *dev);
  if (!des) return badInput(des.message());
  CheckOptions opt;
  if (const auto* t = a.get("--tol")) {
    if (!parseNumber(*t, opt.tolerance) || !(opt.tolerance >= 0))
      return badInput("--tol: expected a non-negative number of mm");
  }
  // Tool access (a screwdriver per screw) is a warning by default: the spec's validity rules do
  // not include it. --tool-access error makes it part of the verdict; off skips it.
  std::string toolMode = a.get("--tool-access") ? *a.get("--tool-access") : "warn";
  if (toolMode != "warn" && toolMode != "error" && toolMode != "off")
    return badInput("--tool-access: expected warn, error or off, not '" + toolMode + "'");
  ToolAccessOptions toolOpt;
  double x = 0;
  if (const auto* t = a.get("--tool-radius")) {
    if (!parseNumber(*t, x) || !(x > 0)) return badInput("--tool-radius: expected a positive number of mm");
    toolOpt.radius = x;
  }
  if (const auto* t = a.get("--tool-length")) {
    if (!parseNumber(*t, x) || !(x > 0)) return badInput("--tool-length: expected a positive number of mm");
    toolOpt.length = x;
  }
  const bool strict = a.has("--strict");
  if (strict && a.get("--tool-access") && toolMode != "error")
    return badInput("--tool-access: --strict requires tool access, it cannot be '" + toolMode + "'");
  MakerReadyOptions mopt;
  mopt.check = opt;
  mopt.tool = toolOpt;
  MakerReadyReport maker;
  if (strict) maker = checkMakerReady(*dev, *des, mopt);
  CheckReport rep = strict ? maker.spec : checkDesign(*dev, *des, opt);
  std::vector<std::string> warnings;
  if (strict) {
    warnings = maker.warnings(*dev);
  } else if (toolMode != "off") {
    for (const auto& t : checkToolAccess(*dev, *des, toolOpt)) warnings.push_back(t.message);
  }
  // Immobilization (lids closed: can a part rattle or fall?) on request; it needs a valid layout.
  if (!strict && a.has("--rattle") && rep.valid()) {
    ImmobilizationReport imm = analyzeImmobilization(*dev, *des);
    if (!imm.available) warnings.push_back("immobilization: not run (" + imm.message + ")");
    for (const auto& p : imm.parts)
      if (p.movable)
        warnings.push_back("immobilization: " + dev->components[size_t(p.component)].id + " can " +
                           (p.canDrop ? "fall" : "rattle") + " (" + p.description + ")");
  }
  const bool valid = strict ? maker.makerReady() : rep.valid() && !(toolMode == "error" && !warnings.empty());
  const MassOptions massOpt;
  const MassProperties mass = centerOfMass(*dev, *des, massOpt);
  if (a.has("--json")) {
    json::Value o = json::Value::object();
    o.set("valid", valid);
    json::Value v = json::Value::array();
    for (const auto& i : rep.issues) {
      json::Value e = json::Value::object();
      e.set("kind", issueKindName(i.kind));
      e.set("component",
            i.component >= 0 ? json::Value(dev->components[size_t(i.component)].id) : json::Value());
      e.set("other", i.other >= 0 ? json::Value(dev->components[size_t(i.other)].id) : json::Value());
      e.set("amount", i.amount);
      if (i.kind == IssueKind::Access) e.set("box", i.box); // the port box (rule 6)
      e.set("message", i.message);
      e.set("reason", i.reason);
      v.push(std::move(e));
    }
    o.set("violations", std::move(v));
    json::Value w = json::Value::array();
    for (const auto& m : warnings) w.push(json::Value(m));
    o.set("warnings", std::move(w));
    o.set("fill_ratio", rep.fillRatio);
    json::Value m = json::Value::object();
    m.set("position", vecToJson(mass.center));
    m.set("mass_g", mass.mass);
    m.set("parts_g", mass.partsMass);
    m.set("screws_g", mass.fastenersMass);
    m.set("mounts_g", mass.mountsMass);
    m.set("enclosure_g", mass.enclosureMass);
    json::Value est = json::Value::array();
    for (int c : mass.estimated) est.push(json::Value(dev->components[size_t(c)].id));
    m.set("estimated", std::move(est)); // parts without mass_g: body volume x estimate_density
    m.set("estimate_density", massOpt.estimateDensity);
    m.set("print_density", massOpt.printDensity);
    o.set("center_of_mass", std::move(m));
    if (dev->balance) {
      json::Value b = json::Value::object();
      b.set("target", vecToJson(dev->balance->target));
      b.set("axes", vecToJson(dev->balance->axes));
      b.set("weight", dev->balance->weight);
      b.set("distance", *mass.balanceDistance);
      o.set("balance", std::move(b));
    }
    if (strict) {
      o.set("spec_valid", rep.valid());
      o.set("maker_ready", maker.makerReady());
      json::Value failed = json::Value::array();
      for (MakerRequirement r : maker.failed()) failed.push(json::Value(makerRequirementName(r)));
      o.set("failed", std::move(failed));
      json::Value counts = json::Value::object();
      counts.set("violations", double(rep.issues.size()));
      // -1: not judged (the layout is not spec-valid, or no LP backend for immobilization).
      const bool immRan = maker.analysesRun && maker.immobilization.available;
      counts.set("loose", immRan ? double(maker.loose.size()) : -1.0);
      counts.set("falling", immRan ? double(maker.dropping) : -1.0);
      counts.set("tool_access", maker.analysesRun ? double(maker.tool.size()) : -1.0);
      o.set("counts", std::move(counts));
    }
    std::fputs(json::write(o, {0, 0}).c_str(), stdout);
  } else {
    for (const auto& i : rep.issues) std::printf("%s\n", i.message.c_str());
    for (const auto& m : warnings)
      std::printf("%s: %s\n", strict || toolMode == "error" ? "error" : "warning", m.c_str());
    std::printf("%s\n", massSummary(*dev, mass, massOpt).c_str());
    if (strict) {
      std::string failed;
      for (MakerRequirement r : maker.failed())
        failed += (failed.empty() ? "" : ", ") + std::string(makerRequirementName(r));
      if (valid)
        std::printf(
            "MAKER-READY: fill ratio %.3f; spec-valid, nothing rattles or falls, every screw can be driven\n",
            rep.fillRatio);
      else
        std::printf("NOT MAKER-READY (%s): %zu violation(s), %zu loose part(s), %zu tool access problem(s)\n",
                    failed.c_str(), rep.issues.size(), maker.loose.size(), maker.tool.size());
    } else if (valid)
      std::printf("VALID: fill ratio %.3f (component boxes / inner volume)\n", rep.fillRatio);
    else
      std::printf("INVALID: %zu violation(s)\n", rep.issues.size() + (rep.valid() ? warnings.size() : 0));
  }
  return valid ? kExitValid : kExitInvalid;
}

} // namespace mw::app
