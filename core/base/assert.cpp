#include "core/base/assert.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace mw {
namespace {

void defaultHandler(const char* expr, const char* msg, const char* file, int line) {
  std::fprintf(stderr, "internal error: %s (%s) at %s:%d\n", msg, expr, file, line);
}

std::atomic<AssertHandler> gHandler{&defaultHandler};

} // namespace

AssertHandler setAssertHandler(AssertHandler handler) {
  return gHandler.exchange(handler ? handler : &defaultHandler);
}

void assertFailed(const char* expr, const char* msg, const char* file, int line) {
  gHandler.load()(expr, msg, file, line);
  std::abort();
}

} // namespace mw
