// A random design state of a device, for the cost tests: positions anywhere in the inner volume's
// bounds, any allowed rotation, approach angles near straight down, a shuffled order; locks applied.
#pragma once

#include "core/base/rng.h"
#include "core/model/design.h"

#include <utility>

namespace mw::test {

inline DesignState randomState(const Device& d, Rng& rng) {
  DesignState s = initialState(d);
  Aabb in;
  for (const auto& v : d.enclosure.inner().vertices) in.extend(v);
  for (size_t c = 0; c < d.components.size(); ++c) {
    auto& cs = s.components[c];
    for (int a = 0; a < 3; ++a) cs.position[a] = rng.uniform(in.lo[a], in.hi[a]);
    const auto& rots = d.components[c].rotationChoices();
    cs.rotation = rots[size_t(rng.below(int(rots.size())))];
    cs.alpha = -kPi / 2 + rng.uniform(-0.3, 0.3);
    cs.beta = rng.uniform(-kPi, kPi);
    applyLocks(d, int(c), cs);
  }
  for (size_t i = s.order.size(); i > 1; --i) std::swap(s.order[i - 1], s.order[size_t(rng.below(int(i)))]);
  return s;
}

} // namespace mw::test
