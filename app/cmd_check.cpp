// `mountwise check DEVICE DESIGN [--json] [--tol MM]`: the same judgement as the GUI's red.
#include "app/cli_args.h"
#include "core/analysis/immobilization.h"
#include "core/analysis/tool_access.h"
#include "core/check/checker.h"
#include "core/io/device_io.h"
#include "core/io/json.h"

#include <cstdlib>

namespace mw::app {

int cmdCheck(int argc, char** argv, int first) {
  Args a(argc, argv, first, {"--tol", "--tool-access", "--tool-radius", "--tool-length"},
         {"--json", "--rattle"});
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
  CheckReport rep = checkDesign(*dev, *des, opt);
  std::vector<std::string> warnings;
  if (toolMode != "off")
    for (const auto& t : checkToolAccess(*dev, *des, toolOpt)) warnings.push_back(t.message);
  // Immobilization (lids closed: can a part rattle or fall?) on request; it needs a valid layout.
  if (a.has("--rattle") && rep.valid()) {
    ImmobilizationReport imm = analyzeImmobilization(*dev, *des);
    if (!imm.available) warnings.push_back("immobilization: not run (" + imm.message + ")");
    for (const auto& p : imm.parts)
      if (p.movable)
        warnings.push_back("immobilization: " + dev->components[size_t(p.component)].id + " can " +
                           (p.canDrop ? "fall" : "rattle") + " (" + p.description + ")");
  }
  const bool valid = rep.valid() && !(toolMode == "error" && !warnings.empty());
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
    std::fputs(json::write(o, {0, 0}).c_str(), stdout);
  } else {
    for (const auto& i : rep.issues) std::printf("%s\n", i.message.c_str());
    for (const auto& m : warnings)
      std::printf("%s: %s\n", toolMode == "error" ? "error" : "warning", m.c_str());
    if (valid)
      std::printf("VALID: fill ratio %.3f (component boxes / inner volume)\n", rep.fillRatio);
    else
      std::printf("INVALID: %zu violation(s)\n", rep.issues.size() + (rep.valid() ? warnings.size() : 0));
  }
  return valid ? kExitValid : kExitInvalid;
}

} // namespace mw::app
