// `mountwise COMMAND --help`: each command's usage, its options with their defaults, and its exit
// codes. The one-screen overview is kUsage (app/cli.cpp); docs/user-guide.md has the walkthrough.
#include "app/help.h"

#include <cstring>

namespace mw::app {
namespace {

struct CommandHelp {
  const char* name;
  const char* text;
};

const CommandHelp kHelp[] = {
    {"gui", R"(usage: mountwise gui [DEVICE] [options]
Opens the desktop app on DEVICE (a device or design file), or on the bundled example.
  --empty                 start with an empty workspace instead of the example
  --screenshot PNG        render, write the window to PNG and exit
  --frames N              frames to render before the screenshot (default 5)
  --size WxH              window size (at least 320x240)
  --select ID             select a part first
  --move ID:X,Y,Z[;...]   move parts first (mm)
  --animate T             show the assembly animation at T in [0, 1]
  --auto                  run the optimizer (the screenshot waits for it)
  --stall-seconds S       stall warning after S seconds without improvement
  --insertion-map         open the insertion map of the --select'ed part
  --export-preview DIR    export into DIR and show the preview
  --save-on-exit DESIGN   write the design when the window closes
  --bench-frames N        time N frames, print the median and 95th percentile
  --bench-phases          with --bench-frames: also time each drawing phase
  --bench-still           with --bench-frames: a still camera instead of orbiting 2 px a frame
  --bench-skip PARTS      with --bench-frames: leave out parts of the picture (comma list of
                          backdrop, opaque, grid, lines, glass, overlay, imgui) to see their cost
  --samples N             MSAA samples of the 3-D view, 1 to 16
  --threads K             optimizer chain threads (1 to 64)
  --no-recover            do not offer to recover unsaved work
  --edit-part FILE        open the part editor on a component file or a .kicad_pcb board
`mountwise [GUI OPTIONS]` (no command) is `mountwise gui [GUI OPTIONS]`.
Assets (part library, examples) come from $MOUNTWISE_ASSETS or <prefix>/share/mountwise.
)"},
    {"design", R"(usage: mountwise design DEVICE -o DESIGN [options]
Places the device's parts, orders them and finds straight insertion paths.
  -o DESIGN               the design file to write (required)
  --seed N                random seed (default 1); same seed and threads: same design
  --time-limit S          seconds (default 120); then the best design is written, "valid": false
  --threads K             chain threads, 1 to 256 (default 1)
  --method M              pt (default), interleaved, pt-bfgs or bfgs
  --chains N              parallel-tempering chains, 2 to 64 (default 10)
  --stall S               report a stall after S seconds without improvement (default 10)
  --from DESIGN           start from this design instead of the initial layout
  --plan-interval N       run the assembly planner every N iterations (default 200; 0: off)
  --block-iterations N    iterations each chain runs between swaps (default 16; threads meet once a block)
  --restart-iterations N  a stage not valid after N iterations restarts the search with fresh random
                          streams, N doubling each time (default 40000; 0: never)
  --balance-moves N       centre-of-mass refiner proposals when the device has a balance goal
                          (default 1500; 0: off)
  --balance-time S        the refiner's time budget in seconds (default 30)
  --no-balance            skip the centre-of-mass refiner (docs/balance.md)
  --no-incremental        place all parts at once (not largest first)
  --numeric-gradient      central differences instead of the analytic gradient (benchmarks)
  --reproducible          write "seconds": 0 so that reruns are byte-identical
  --cpu-clock             time limit in CPU seconds (benchmarks)
  --timings               where the time went (CPU seconds per phase) on stderr (benchmarks)
  --schedule S            which thread runs which chain (benchmarks; the design is the same):
                          adaptive (default: homes from 20 active parts), homes (replicas keep a
                          home thread), shared (any free thread takes the next chain)
  --homes-from N          adaptive: homes for stages of at least N active parts (default 20)
  --no-affinity           the same as --schedule shared
  --timings-trace FILE    with --timings: every batch of blocks, its tasks' CPU and threads
  --quiet                 no progress lines
exit: 0 valid design written, 2 bad input (nothing written), 3 time limit reached.
)"},
    {"check", R"(usage: mountwise check DEVICE DESIGN [options]
Checks a design against the validity rules (../shared/spec/device-format.md).
  --json                  the verdict, violations and warnings as JSON
  --tol MM                penetration still counted as touching (default 0.05)
  --tool-access MODE      screwdriver access per screw: warn (default), error or off
  --tool-radius MM        screwdriver shaft radius (default 2.5)
  --tool-length MM        screwdriver length from the head (default 120)
  --rattle                also test whether parts can rattle or fall (lids closed)
exit: 0 valid, 1 invalid, 2 bad input.
)"},
    {"plan", R"(usage: mountwise plan DEVICE DESIGN -o DESIGN2 [options]
Keeps the layout of DESIGN and computes an assembly order and straight insertion paths.
  -o, --out DESIGN2       the planned design to write (required)
  --cone-angle DEG        directions sampled within DEG of each lid's inward normal (default 60)
  --cone-step DEG         spacing of the sampled directions (default 5)
  --grid-step DEG         spacing of the fine fallback search (default 3)
  --no-grid               skip the fine fallback search
  --no-arrangement        skip the arrangement fallback
  --quiet                 no summary
exit: 0 planned and valid, 1 no plan or invalid layout (written with "valid": false), 2 bad input.
)"},
    {"export", R"(usage: mountwise export DEVICE DESIGN --out DIR [options]
Writes the printable enclosure, mounts and lids: enclosure.stl, lid_K.stl and print.3mf.
  --out, -o DIR           output folder (required)
  --force                 export even a design that check rejects
  --no-3mf                STL files only
  --clearance MM          clearance around port cut-outs (default 0.5)
  --pilot F               pilot hole diameter as a fraction of the screw's (default 0.8)
  --quiet                 no summary
exit: 0 written, 2 bad input or a failed boolean.
)"},
    {"import", R"(usage: mountwise import MESH -o DEVICE [options]
Makes a device file (no parts yet) whose enclosure is the convex hull of a mesh:
STL, OBJ, OFF, PLY (millimetres) or glTF/GLB (metres). Where a closed mesh is
concave (an L, a U, a notch), keep-outs (convex pieces of hull minus mesh, CGAL)
cut the rest away; the summary says how much volume that approximation gives away.
  -o, --out DEVICE        the device file to write (required)
  --wall MM               wall thickness (default 2)
  --scale S               multiply every coordinate by S (file units -> mm)
  --name NAME             the device's name (default: the mesh file's name)
  --max-hull-vertices N   simplify a larger hull to N vertices (default 2000; 0: no limit)
  --max-volume-loss P     refuse a simplification that loses more than P% of the volume (default 5)
  --convex                the convex hull only, no keep-outs (the behaviour before keep-outs)
  --max-keepouts N        merge the convex pieces down to at most N keep-outs (default 16)
  --min-piece-volume P    a piece under P% of the hull's volume is merged or left in (default 0.2)
  --quiet                 no summary
exit: 0 written, 2 bad input (nothing written).
)"},
    {"import-board", R"(usage: mountwise import-board BOARD.kicad_pcb (-o PART | --library) [options]
Makes a component file from a KiCad board: the outline as the board box, footprints merged into
body and port boxes (connectors at the edge get access), mounting holes as screws.
  -o, --out PART          the component file to write
  --library               save it into My parts (the user library) instead
  --name NAME             the part's id and name (default: the board's file name and title)
  --max-boxes N           merge the footprints down to N boxes (default 12)
  --quiet                 no summary
exit: 0 written, 2 bad input (nothing written).
)"},
    {"bom", R"(usage: mountwise bom DEVICE [-o FILE.csv]
Writes the bill of materials as CSV: a line per part with its count and screws, a line per screw
size, the printed bodies.
  -o, --out FILE.csv      the file to write (atomically); default: standard output
exit: 0 written, 2 bad input (nothing written).
)"},
};

} // namespace

const char* commandHelp(const std::string& command) {
  for (const CommandHelp& h : kHelp)
    if (command == h.name) return h.text;
  return nullptr;
}

bool asksForHelp(int argc, char** argv, int first) {
  for (int i = first; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) return true;
  return false;
}

} // namespace mw::app
