// Help text of each command (`mountwise COMMAND --help`).
#pragma once

#include <string>

namespace mw::app {

// The usage and options of a command; nullptr for an unknown command.
const char* commandHelp(const std::string& command);

// True when argv[first..] holds --help or -h.
bool asksForHelp(int argc, char** argv, int first);

} // namespace mw::app
