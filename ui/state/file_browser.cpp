#include "ui/state/file_browser.h"

#include "core/io/file_io.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace mw::ui {
namespace {

namespace fs = std::filesystem;

bool endsWithNoCase(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) !=
        std::tolower(static_cast<unsigned char>(suffix[i])))
      return false;
  return true;
}

std::string expandHome(const std::string& p) {
  if (p == "~" || p.rfind("~/", 0) == 0) {
    const char* home = std::getenv("HOME");
    if (home && *home) return std::string(home) + p.substr(1);
  }
  return p;
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

} // namespace

bool matchesType(const FileType& t, const std::string& name) {
  if (t.suffixes.empty()) return true;
  return std::any_of(t.suffixes.begin(), t.suffixes.end(),
                     [&](const std::string& s) { return endsWithNoCase(name, s); });
}

bool browseTo(FileBrowser& b, const std::string& folder) {
  std::error_code ec;
  fs::path p = fs::path(expandHome(folder.empty() ? std::string(".") : folder));
  p = fs::absolute(p, ec).lexically_normal();
  if (p.has_filename() == false && p != p.root_path()) p = p.parent_path(); // drop a trailing '/'
  if (!fs::is_directory(p, ec)) {
    b.listError = p.string() + ": not a folder";
    return false;
  }
  std::vector<FileEntry> entries;
  fs::directory_iterator it(p, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    b.listError = p.string() + ": " + ec.message();
    return false;
  }
  const FileType* type = b.currentType();
  for (fs::directory_iterator end; it != end; it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    if (!b.showHidden && !name.empty() && name[0] == '.') continue;
    std::error_code e2;
    const bool dir = it->is_directory(e2);
    if (!dir) {
      if (b.mode == BrowseMode::ChooseFolder) continue;
      if (!it->is_regular_file(e2)) continue;
      if (type && !matchesType(*type, name)) continue;
    }
    FileEntry fe;
    fe.name = name;
    fe.folder = dir;
    fe.bytes = dir ? 0 : it->file_size(e2);
    entries.push_back(std::move(fe));
  }
  std::sort(entries.begin(), entries.end(), [](const FileEntry& a, const FileEntry& c) {
    if (a.folder != c.folder) return a.folder;
    const std::string la = lower(a.name), lc = lower(c.name);
    return la != lc ? la < lc : a.name < c.name;
  });
  b.folder = p.string();
  b.entries = std::move(entries);
  b.listError.clear();
  return true;
}

void browseUp(FileBrowser& b) {
  const fs::path p(b.folder);
  if (p.has_parent_path() && p.parent_path() != p) browseTo(b, p.parent_path().string());
}

void refreshListing(FileBrowser& b) { browseTo(b, b.folder); }

void clickEntry(FileBrowser& b, const FileEntry& e) {
  if (e.folder)
    browseTo(b, (fs::path(b.folder) / e.name).string());
  else
    b.name = e.name;
}

std::string chosenPath(const FileBrowser& b) {
  std::string n = b.name;
  while (!n.empty() && std::isspace(static_cast<unsigned char>(n.back()))) n.pop_back();
  while (!n.empty() && std::isspace(static_cast<unsigned char>(n.front()))) n.erase(n.begin());
  if (n.empty()) return b.mode == BrowseMode::ChooseFolder ? b.folder : std::string();
  n = expandHome(n);
  fs::path p(n);
  if (p.is_relative()) p = fs::path(b.folder) / p;
  std::string out = p.lexically_normal().string();
  if (b.mode == BrowseMode::SaveFile) {
    const FileType* t = b.currentType();
    if (t && !t->suffixes.empty() && !matchesType(*t, out)) {
      // "robot.json" for a project type becomes "robot.design.json", not "robot.json.design.json".
      const std::string& add = t->suffixes.front();
      if (endsWithNoCase(out, ".json") && endsWithNoCase(add, ".json")) out.resize(out.size() - 5);
      out += add;
    }
  }
  return out;
}

std::string recentFilesPath() {
  const char* state = std::getenv("XDG_STATE_HOME");
  if (state && *state) return std::string(state) + "/mountwise/recent.txt";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::string(home) + "/.local/state/mountwise/recent.txt";
  return {};
}

RecentFiles loadRecentFiles(const std::string& path) {
  RecentFiles r;
  if (path.empty()) return r;
  std::ifstream in(path);
  std::error_code ec;
  for (std::string line; std::getline(in, line) && r.paths.size() < r.limit;)
    if (!line.empty() && fs::is_regular_file(line, ec) &&
        std::find(r.paths.begin(), r.paths.end(), line) == r.paths.end())
      r.paths.push_back(line);
  return r;
}

void rememberRecent(RecentFiles& r, const std::string& file, const std::string& path) {
  std::error_code ec;
  const std::string abs = fs::absolute(file, ec).lexically_normal().string();
  r.paths.erase(std::remove(r.paths.begin(), r.paths.end(), abs), r.paths.end());
  r.paths.insert(r.paths.begin(), abs);
  if (r.paths.size() > r.limit) r.paths.resize(r.limit);
  if (path.empty()) return;
  fs::create_directories(fs::path(path).parent_path(), ec);
  std::string text;
  for (const auto& p : r.paths) text += p + "\n";
  (void)writeFileAtomic(path, text); // the list is a convenience: a read-only state dir is no error
}

std::string defaultFolder(const std::string& projectPath, const RecentFiles& recent,
                          const std::string& fallback) {
  std::error_code ec;
  if (!projectPath.empty()) {
    const fs::path dir = fs::absolute(projectPath, ec).parent_path();
    if (fs::is_directory(dir, ec)) return dir.string();
  }
  for (const auto& p : recent.paths) {
    const fs::path dir = fs::path(p).parent_path();
    if (fs::is_directory(dir, ec)) return dir.string();
  }
  if (!fallback.empty() && fs::is_directory(fallback, ec))
    return fs::absolute(fallback, ec).lexically_normal().string();
  return fs::current_path(ec).string();
}

} // namespace mw::ui
