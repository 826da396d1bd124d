#include "core/model/device.h"

namespace mw {

int Device::indexOf(const std::string& id) const {
  for (size_t i = 0; i < components.size(); ++i)
    if (components[i].id == id) return int(i);
  return -1;
}

double Device::fillRatio() const {
  double v = 0.0;
  for (const auto& c : components) v += c.bodyVolume();
  double inner = enclosure.usableVolume();
  return inner > 0 ? v / inner : 0.0;
}

} // namespace mw
