// Which little picture the palette shows for a part category. Pure logic; icons.cpp draws them.
#pragma once

#include <glm/vec4.hpp>

#include <string>

namespace mw::ui {

enum class PartIcon {
  Enclosure,
  Board,
  Motor,
  Servo,
  Battery,
  Sensor,
  Light,
  Speaker,
  Switch,
  Radio,
  Generic
};

// Matches words in the (lower-case) category, then in the id, so "dc_motor", "servo" or a missing
// category with id "battery_6xAA" all get a sensible icon.
PartIcon partIconFor(const std::string& category, const std::string& id = "");

// The category's colour: the palette icon's tint and the part's colour in the workspace, so the
// two read as the same thing.
glm::vec4 partIconColor(PartIcon icon);

} // namespace mw::ui
