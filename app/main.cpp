// The only main() of Mountwise: the command line (design, check, export, plan) and the app.
#include "app/cli.h"

#include <dlfcn.h>

namespace {

// CLP pulls in LAPACK and with it the system BLAS; where that is OpenBLAS (Debian's default when
// installed), its constructor starts one thread per core that spins for about 0.1 s of CPU before it
// sleeps. Our LPs are small and never need threaded BLAS, and on a 2-core machine that spinning
// thread takes a core from `design --threads 2`: a 16-part design took 0.20-0.22 s instead of 0.17
// (docs/benchmarks.md, threads, session 17). The environment variable OPENBLAS_NUM_THREADS comes too
// late here (the library is loaded before main), so OpenBLAS's own calls are looked up: one thread
// from now on, then its pool stopped. Without OpenBLAS the symbols are absent and nothing happens.
void stopBlasThreads() {
  using SetThreads = void (*)(int);
  using Shutdown = int (*)();
  if (auto set = reinterpret_cast<SetThreads>(::dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
  if (auto stop = reinterpret_cast<Shutdown>(::dlsym(RTLD_DEFAULT, "blas_thread_shutdown_"))) stop();
}

} // namespace

int main(int argc, char** argv) {
  stopBlasThreads();
  return mw::app::runCli(argc, argv);
}
