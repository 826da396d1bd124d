// A device: an enclosure, a clearance margin and the components to place (the device file).
#pragma once

#include "core/model/balance_goal.h"
#include "core/model/component.h"
#include "core/model/enclosure.h"

#include <optional>
#include <string>
#include <vector>

namespace mw {

struct Device {
  std::string name;
  Enclosure enclosure;
  double margin = 1.0; // epsilon of the overlap cost: clearance the optimizer keeps (mm)
  std::vector<Component> components;
  std::optional<BalanceGoal> balance; // the "balance" extension key

  int indexOf(const std::string& id) const; // -1 when absent
  // Component body volume over the inner volume (the checker's fill ratio).
  double fillRatio() const;
};

} // namespace mw
