// Shared argument parsing and exit codes of the command line. Each command lives in its own
// app/cmd_*.cpp so that the commands can grow independently.
#pragma once

#include "core/base/result.h"
#include "core/model/device.h"

#include <cctype>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace mw::app {

constexpr int kExitValid = 0;
constexpr int kExitInvalid = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitTimeLimit = 3;

extern const char* kUsage;

inline int badInput(const std::string& msg) {
  std::fprintf(stderr, "error: %s\n", msg.c_str());
  return kExitBadInput;
}

// Parses a strictly positive/non-negative number option; returns false on junk.
bool parseNumber(const std::string& text, double& out);

struct Args {
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> options; // --name value
  std::vector<std::string> flags;                           // --name
  std::string error;

  // Options that take a value; anything else starting with "--" is a flag.
  Args(int argc, char** argv, int first, const std::vector<std::string>& valued,
       const std::vector<std::string>& known) {
    for (int i = first; i < argc; ++i) {
      std::string a = argv[i];
      if (a.size() > 1 && a[0] == '-' &&
          !(a.size() > 1 && (std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.'))) {
        bool isValued = false;
        for (const auto& v : valued) isValued |= v == a;
        bool isKnown = isValued;
        for (const auto& k : known) isKnown |= k == a;
        if (!isKnown) {
          error = "unknown option '" + a + "'";
          return;
        }
        if (isValued) {
          if (i + 1 >= argc) {
            error = "option '" + a + "' needs a value";
            return;
          }
          options.emplace_back(a, argv[++i]);
        } else {
          flags.push_back(a);
        }
      } else {
        positional.push_back(a);
      }
    }
  }
  const std::string* get(const std::string& name) const {
    for (const auto& o : options)
      if (o.first == name) return &o.second;
    return nullptr;
  }
  bool has(const std::string& name) const {
    for (const auto& f : flags)
      if (f == name) return true;
    return false;
  }
};

// Reads a device file and refuses impossible devices (a part that fits in no allowed rotation, a
// lock outside the inner volume): every command treats those as bad input (exit 2).
Result<Device> loadDeviceForCommand(const std::string& path);

// One function per command; argv[first..] are the command's own arguments.
int cmdCheck(int argc, char** argv, int first);
int cmdDesign(int argc, char** argv, int first);
int cmdExport(int argc, char** argv, int first);
int cmdPlan(int argc, char** argv, int first);
int cmdImport(int argc, char** argv, int first);
int cmdImportBoard(int argc, char** argv, int first);
int cmdGui(int argc, char** argv, int first);
int cmdBom(int argc, char** argv, int first);

} // namespace mw::app
