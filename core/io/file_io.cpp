#include "core/io/file_io.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mw {

Result<std::string> readFile(const std::string& path, const ReadFileOptions& opt) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return Status::error(ErrorKind::Io, "cannot open '" + path + "': " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) return Status::error(ErrorKind::Io, "'" + path + "' is a directory, not a file");
  if (!S_ISREG(st.st_mode)) return Status::error(ErrorKind::Io, "'" + path + "' is not a regular file");
  if (size_t(st.st_size) > opt.maxBytes)
    return Status::error(ErrorKind::Io, "'" + path + "' is " + std::to_string(st.st_size / (1024 * 1024)) +
                                            " MB; files over " +
                                            std::to_string(opt.maxBytes / (1024 * 1024)) + " MB are refused");
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Status::error(ErrorKind::Io, "cannot open '" + path + "': " + std::strerror(errno));
  std::string data;
  data.resize(size_t(st.st_size));
  size_t got = 0;
  while (got < data.size()) {
    ssize_t n = ::read(fd, &data[got], data.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      int e = errno;
      ::close(fd);
      return Status::error(ErrorKind::Io, "cannot read '" + path + "': " + std::strerror(e));
    }
    if (n == 0) break;
    got += size_t(n);
  }
  ::close(fd);
  data.resize(got);
  return data;
}

namespace {

std::string directoryOf(const std::string& path) {
  if (path.find('/') == std::string::npos) return ".";
  std::string dir = path.substr(0, path.rfind('/'));
  return dir.empty() ? "/" : dir;
}

// "<name>.tmp-<pid>-<n>" or "<name>.tmp-<pid>" -> pid, or 0 when `entry` is not one of ours.
pid_t temporaryOwner(const std::string& entry, const std::string& name) {
  const std::string prefix = name + ".tmp-";
  if (entry.size() <= prefix.size() || entry.compare(0, prefix.size(), prefix) != 0) return 0;
  long pid = 0;
  size_t i = prefix.size();
  for (; i < entry.size() && entry[i] >= '0' && entry[i] <= '9'; ++i) pid = pid * 10 + (entry[i] - '0');
  if (i == prefix.size() || pid <= 0 || pid > (1L << 22)) return 0;
  if (i < entry.size()) { // "-<n>"
    if (entry[i] != '-' || i + 1 == entry.size()) return 0;
    for (++i; i < entry.size(); ++i)
      if (entry[i] < '0' || entry[i] > '9') return 0;
  }
  return pid_t(pid);
}

} // namespace

int removeStaleTemporaries(const std::string& path) {
  const std::string dir = directoryOf(path);
  const std::string name = path.substr(path.find('/') == std::string::npos ? 0 : path.rfind('/') + 1);
  DIR* d = ::opendir(dir.c_str());
  if (!d) return 0;
  int removed = 0;
  while (const dirent* e = ::readdir(d)) {
    const pid_t owner = temporaryOwner(e->d_name, name);
    // Only a writer that no longer exists: a live process may be between its write and rename.
    if (owner == 0 || owner == ::getpid() || ::kill(owner, 0) == 0 || errno != ESRCH) continue;
    if (::unlink((dir + "/" + e->d_name).c_str()) == 0) ++removed;
  }
  ::closedir(d);
  return removed;
}

Status writeFileAtomic(const std::string& path, const std::string& bytes) {
  // One name per call, so that two threads saving the same path never share a temporary.
  static std::atomic<unsigned> serial{0};
  removeStaleTemporaries(path);
  std::string tmp = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(serial++);
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Status::error(ErrorKind::Io, "cannot write '" + path + "': " + std::strerror(errno));
  size_t put = 0;
  while (put < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + put, bytes.size() - put);
    if (n < 0) {
      if (errno == EINTR) continue;
      int e = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      return Status::error(ErrorKind::Io, "cannot write '" + path + "': " + std::strerror(e));
    }
    put += size_t(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    int e = errno;
    ::unlink(tmp.c_str());
    return Status::error(ErrorKind::Io, "cannot flush '" + path + "': " + std::strerror(e));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    int e = errno;
    ::unlink(tmp.c_str());
    return Status::error(ErrorKind::Io, "cannot replace '" + path + "': " + std::strerror(e));
  }
  // Make the rename itself durable.
  const std::string dir = directoryOf(path);
  int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return Status::ok();
}

} // namespace mw
