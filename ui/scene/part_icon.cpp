#include "ui/scene/part_icon.h"

#include <array>
#include <cctype>
#include <utility>

namespace mw::ui {
namespace {

PartIcon match(const std::string& text) {
  std::string s;
  for (char c : text) s.push_back(char(std::tolower(static_cast<unsigned char>(c))));
  // Order matters: "servo motor" is a servo, "motor driver" a board, "power switch" a switch.
  static const std::array<std::pair<const char*, PartIcon>, 30> kWords = {{
      {"enclosure", PartIcon::Enclosure}, {"servo", PartIcon::Servo},       {"switch", PartIcon::Switch},
      {"button", PartIcon::Switch},       {"driver", PartIcon::Board},      {"board", PartIcon::Board},
      {"controller", PartIcon::Board},    {"arduino", PartIcon::Board},     {"mcu", PartIcon::Board},
      {"shield", PartIcon::Board},        {"motor", PartIcon::Motor},       {"stepper", PartIcon::Motor},
      {"battery", PartIcon::Battery},     {"power", PartIcon::Battery},     {"cell", PartIcon::Battery},
      {"sensor", PartIcon::Sensor},       {"ultrasonic", PartIcon::Sensor}, {"imu", PartIcon::Sensor},
      {"camera", PartIcon::Sensor},       {"led", PartIcon::Light},         {"light", PartIcon::Light},
      {"display", PartIcon::Light},       {"speaker", PartIcon::Speaker},   {"buzzer", PartIcon::Speaker},
      {"audio", PartIcon::Speaker},       {"radio", PartIcon::Radio},       {"bluetooth", PartIcon::Radio},
      {"wifi", PartIcon::Radio},          {"wireless", PartIcon::Radio},    {"module", PartIcon::Board},
  }};
  for (const auto& [word, icon] : kWords)
    if (s.find(word) != std::string::npos) return icon;
  return PartIcon::Generic;
}

} // namespace

PartIcon partIconFor(const std::string& category, const std::string& id) {
  PartIcon i = match(category);
  if (i == PartIcon::Generic) i = match(id);
  return i;
}

glm::vec4 partIconColor(PartIcon icon) {
  switch (icon) {
  case PartIcon::Enclosure:
    return {0.62f, 0.74f, 0.88f, 1.0f};
  case PartIcon::Board:
    return {0.30f, 0.66f, 0.44f, 1.0f};
  case PartIcon::Motor:
    return {0.90f, 0.56f, 0.26f, 1.0f};
  case PartIcon::Servo:
    return {0.36f, 0.56f, 0.92f, 1.0f};
  case PartIcon::Battery:
    return {0.92f, 0.78f, 0.30f, 1.0f};
  case PartIcon::Sensor:
    return {0.28f, 0.74f, 0.78f, 1.0f};
  case PartIcon::Light:
    return {0.96f, 0.66f, 0.36f, 1.0f};
  case PartIcon::Speaker:
    return {0.66f, 0.50f, 0.86f, 1.0f};
  case PartIcon::Switch:
    return {0.70f, 0.72f, 0.76f, 1.0f};
  case PartIcon::Radio:
    return {0.46f, 0.70f, 0.96f, 1.0f};
  case PartIcon::Generic:
    return {0.66f, 0.68f, 0.72f, 1.0f};
  }
  return {0.66f, 0.68f, 0.72f, 1.0f};
}

} // namespace mw::ui
