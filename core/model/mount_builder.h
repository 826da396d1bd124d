// Builds a component's printed mount from its pose (rebuilt whenever the component moves).
#pragma once

#include "core/model/device.h"
#include "core/model/mount.h"

namespace mw {

struct MountOptions {
  double bossClearance = 0.8;  // pillar half-width = screw radius + this (M3: a 4.6 mm square pillar)
  double wallBite = 1.0;       // how far a pillar reaches into the wall it attaches to (mm); reduced
                               // near slanted faces so the pillar stays inside the hull
  double cradleFraction = 0.5; // a screwless part's cradle spans this fraction of its face per axis
  double clipThickness = 2.0;  // a clip cheek's thickness (mm): five 0.4 mm perimeters
  double clipGrip = 6.0;       // how far a cheek grips up the part's side (mm; at most half its height)
};

// The mount of `component` at (position, rotation). `choices` gives a direction per fastener
// (kMountAuto or out of range: the shortest sound candidate). Components without "mount" get an
// empty mount. Deterministic; allocates only the pieces.
ComponentMount buildMount(const Device& device, int component, const Vec3& position, int rotation,
                          const std::vector<uint8_t>& choices = {}, const MountOptions& opt = {});
// The same into `out`, reusing its pieces' buffers.
void buildMount(const Device& device, int component, const Vec3& position, int rotation,
                const std::vector<uint8_t>& choices, const MountOptions& opt, ComponentMount& out);

// The choices that rebuild `saved` (a mount read from a design file, which stores the pieces but
// not the directions): per fastener, the direction whose piece has the vertices of one of the saved
// pieces (1e-6 mm), else kMountAuto. Empty when every fastener is auto. So a design opened and
// saved again keeps the mounts it was saved with.
std::vector<uint8_t> recoverMountChoices(const Device& device, int component, const Vec3& position,
                                         int rotation, const ComponentMount& saved,
                                         const MountOptions& opt = {});

} // namespace mw
