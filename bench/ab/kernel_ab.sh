#!/bin/bash
# Builds bench/ab/kernel_ab.cpp against a base commit and against the work tree, checks that every
# value agrees, and times / counts both (docs/benchmarks.md, "Kernels, session 15"). At idle priority.
#   bench/ab/kernel_ab.sh BASE_COMMIT [OUT_DIR=/tmp/kernel_ab]
set -eu
echo 19 > /proc/self/autogroup 2>/dev/null || true
root=$(cd "$(dirname "$0")/../.." && pwd)
base=$1
out=${2:-/tmp/kernel_ab}
mkdir -p "$out/base"
git -C "$root" archive "$base" core tests/core/geometry | tar -x -C "$out/base"
build() { # tree binary
  nice -n 19 g++ -O3 -DNDEBUG -D_GNU_SOURCE -std=c++17 -I "$1" -isystem /usr/include/eigen3 \
    -isystem /usr/include/coin "$root/bench/ab/kernel_ab.cpp" "$1"/core/geometry/{signed_distance,gjk,polytope,convex_hull,shape}.cpp \
    "$1"/core/base/{assert,lp_solver}.cpp -o "$2" -lClpSolver -lClp -lCoinUtils -llapack -lblas -lbz2 -lz -lm
}
build "$out/base" "$out/ab_base"
build "$root" "$out/ab_new"
nice -n 19 "$out/ab_base" dump "$out/base.bin" 4000 0
nice -n 19 "$out/ab_new" dump "$out/new.bin" 4000 0
cmp "$out/base.bin" "$out/new.bin" && echo "every value bit-identical (4000 pairs x 9 types, both orders, 5 caps)"
uptime
for r in 1 2 3; do
  for b in ab_base ab_new; do echo "== $b"; nice -n 19 "$out/$b" time 1000 31 "vs mount"; done
done
uptime
if command -v valgrind >/dev/null; then
  for b in ab_base ab_new; do
    for t in "capsule vs mount-piece" "swept-box vs mount-piece"; do
      for p in 0 4; do
        nice -n 19 valgrind --tool=cachegrind --cache-sim=no --branch-sim=yes \
          --cachegrind-out-file="$out/cg.$p" "$out/$b" count $p "$t" 2>/dev/null
      done
      echo "$b $t (per query: Ir Bc Bcm Bi Bim)"
      paste <(grep '^summary:' "$out/cg.4" | cut -d' ' -f2-) <(grep '^summary:' "$out/cg.0" | cut -d' ' -f2-) |
        awk '{n = NF / 2; for (i = 1; i <= n; i++) printf "%.1f ", ($i - $(i + n)) / 4000; print ""}'
    done
  done
fi
