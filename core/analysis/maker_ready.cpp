#include "core/analysis/maker_ready.h"

namespace mw {

const char* makerRequirementName(MakerRequirement r) {
  switch (r) {
  case MakerRequirement::SpecValid:
    return "spec";
  case MakerRequirement::Immobilized:
    return "immobilization";
  case MakerRequirement::Drivable:
    return "tool access";
  }
  return "?";
}

std::vector<MakerRequirement> MakerReadyReport::failed() const {
  std::vector<MakerRequirement> out;
  if (!spec.valid())
    return {MakerRequirement::SpecValid, MakerRequirement::Immobilized, MakerRequirement::Drivable};
  if (!analysesRun || !immobilization.available || !loose.empty())
    out.push_back(MakerRequirement::Immobilized);
  if (!analysesRun || !tool.empty()) out.push_back(MakerRequirement::Drivable);
  return out;
}

std::vector<std::string> MakerReadyReport::warnings(const Device& device) const {
  std::vector<std::string> out;
  if (!analysesRun) return out;
  if (!immobilization.available) out.push_back("immobilization: not run (" + immobilization.message + ")");
  for (const auto& p : loose)
    out.push_back("immobilization: " + device.components[size_t(p.component)].id + " can " +
                  (p.canDrop ? "fall" : "rattle") + " (" + p.description + ")");
  for (const auto& t : tool) out.push_back(t.message);
  return out;
}

MakerReadyReport checkMakerReady(const Device& device, const Design& design, const MakerReadyOptions& opt) {
  MakerReadyReport rep;
  rep.spec = checkDesign(device, design, opt.check);
  if (!rep.spec.valid()) return rep;
  rep.analysesRun = true;
  rep.immobilization = analyzeImmobilization(device, design, opt.immobilization);
  for (const auto& p : rep.immobilization.parts)
    if (p.movable) {
      rep.loose.push_back(p);
      rep.dropping += p.canDrop ? 1 : 0;
    }
  rep.tool = checkToolAccess(device, design, opt.tool);
  return rep;
}

} // namespace mw
