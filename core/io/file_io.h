// Reading whole files with clear errors, and atomic saves (write a temporary, fsync, rename).
#pragma once

#include "core/base/result.h"

#include <string>

namespace mw {

struct ReadFileOptions {
  size_t maxBytes = 256u * 1024 * 1024; // larger files are refused with a message, not read
};

// The file's bytes; errors name the path ("cannot open 'x.json': No such file or directory",
// "'dir' is a directory").
Result<std::string> readFile(const std::string& path, const ReadFileOptions& opt = {});

// Writes `bytes` to `path` so that a crash leaves either the old file or the new one, never a torn
// file: the data goes to "<path>.tmp-<pid>-<n>" in the same directory, is flushed with fsync, and
// is renamed over `path`. Temporaries left by a writer that was killed are removed first.
Status writeFileAtomic(const std::string& path, const std::string& bytes);

// Removes "<path>.tmp-<pid>[-<n>]" files whose process no longer exists; returns how many.
int removeStaleTemporaries(const std::string& path);

} // namespace mw
