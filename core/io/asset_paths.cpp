#include "core/io/asset_paths.h"

#include <cstdlib>
#include <filesystem>

namespace mw {

namespace fs = std::filesystem;

AssetLookup currentAssetLookup() {
  AssetLookup l;
  if (const char* e = std::getenv(kAssetsEnvironmentVariable)) l.environment = e;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) l.executable = exe.string();
  return l;
}

bool isAssetsDir(const std::string& dir) {
  std::error_code ec;
  return !dir.empty() && fs::is_directory(fs::path(dir) / "components", ec) &&
         fs::is_directory(fs::path(dir) / "devices", ec);
}

Result<std::string> findAssetsDir(const AssetLookup& lookup) {
  const std::string var = kAssetsEnvironmentVariable;
  if (!lookup.environment.empty()) {
    if (isAssetsDir(lookup.environment)) return lookup.environment;
    return Status::error(ErrorKind::Io, var + "='" + lookup.environment +
                                            "' is not an assets folder (it needs components/ and devices/)");
  }
  if (lookup.executable.empty())
    return Status::error(ErrorKind::Io,
                         "no assets: the program's own path is unknown and " + var +
                             " is not set (set it to the folder with components/ and devices/)");
  // lexically_normal: "/usr/bin/../share/mountwise" reads "/usr/share/mountwise" in messages.
  const fs::path installed =
      (fs::path(lookup.executable).parent_path() / ".." / "share" / "mountwise").lexically_normal();
  if (isAssetsDir(installed.string())) return installed.string();
  return Status::error(ErrorKind::Io, "no assets: '" + installed.string() +
                                          "' (next to the program) has no components/ and devices/, and " +
                                          var + " is not set (reinstall, or set it to the assets folder)");
}

} // namespace mw
