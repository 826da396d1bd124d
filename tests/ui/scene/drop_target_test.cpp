// A palette part lands where it is dropped, not where the pointer's ray meets the glass lid
// (issue 16, item 3).
#include "tests/ui/ui_fixtures.h"

#include "core/model/rotation.h"
#include "ui/scene/drop_target.h"
#include "ui/state/editing.h"
#include "ui/state/snapping.h"

#include <glm/trigonometric.hpp>

#include <algorithm>

using namespace mw;
using namespace mw::ui;

TEST_CASE("in the default isometric view a battery dropped on the free floor at the back lands there") {
  // The issue's steps: a box from the palette, an Arduino Nano dropped at the front, then a 2xAA
  // holder aimed at the free floor at the back, in the app's default three-quarter view.
  AppState st;
  AppState* s = &st;
  s->camera.setViewport(1000, 800);
  s->camera.setAngles(glm::radians(-60.0f), glm::radians(28.0f));
  s->library = loadPartLibrary(test::assetPath(""));
  addBuiltinEnclosures(s->library);
  auto find = [&](const std::string& id) {
    const auto it = std::find_if(s->library.parts.begin(), s->library.parts.end(),
                                 [&](const PartInfo& p) { return p.id == id; });
    REQUIRE(it != s->library.parts.end());
    return *it;
  };
  dropPart(*s, defaultServices(), find("box"), glm::vec3(0.0f));
  REQUIRE(s->document);
  REQUIRE(s->document->device);
  frameScene(*s);
  const PartInfo battery = find("holder_2xaa");
  const Aabb inner = innerBounds(s->document->device->enclosure);
  dropPart(*s, defaultServices(), find("arduino_nano"), glm::vec3(0.0f, -25.0f, float(inner.lo.z())));
  REQUIRE(s->document->componentCount() == 1);
  frameScene(*s);
  const Device& dev = *s->document->device;
  const int n = s->document->componentCount();
  // A free spot on the floor towards the back (+y, away from the viewer): the floor point whose
  // footprint (the holder's size) overlaps no part. Found by scanning, then projected to a pixel.
  const glm::vec3 size = battery.size;
  glm::vec3 spot(0.0f);
  bool found = false;
  int busy = 0, hidden = 0; // spots rejected: a part there, a part in front of it
  for (double y = inner.hi.y() - 0.5 * size.y - 1.0; y > 0 && !found; y -= 2.0)
    for (double x = inner.lo.x() + 0.5 * size.x + 1.0; x < inner.hi.x() - 0.5 * size.x - 1.0 && !found;
         x += 2.0) {
      Aabb foot;
      foot.lo = Vec3(x - 0.5 * size.x - 2, y - 0.5 * size.y - 2, inner.lo.z());
      foot.hi = Vec3(x + 0.5 * size.x + 2, y + 0.5 * size.y + 2, inner.lo.z() + size.z + 2);
      bool free = true;
      for (int c = 0; c < n && free; ++c) {
        const Aabb b = partBounds(dev, s->document->state, c);
        free = !((b.lo.array() < foot.hi.array()).all() && (foot.lo.array() < b.hi.array()).all());
      }
      if (!free) {
        ++busy;
        continue;
      }
      // ... and in sight: no part in front of it along the pointer's ray.
      const glm::vec3 p(float(x), float(y), float(inner.lo.z()));
      const glm::vec3 q = s->camera.project(p);
      const PickHit h = pick(s->scene, s->camera.screenRay(q.x, q.y));
      if (h && !s->scene.items[size_t(h.item)].transparent) {
        ++hidden;
        continue;
      }
      spot = p;
      found = true;
    }
  INFO("inner " << inner.lo.transpose() << " .. " << inner.hi.transpose() << "; busy " << busy << ", hidden "
                << hidden);
  REQUIRE(found);
  const glm::vec3 px = s->camera.project(spot);
  const render::Ray ray = s->camera.screenRay(px.x, px.y);
  // The ray meets the glass first, far from the spot: what the old drop used.
  const PickHit first = pick(s->scene, ray);
  if (first && s->scene.items[size_t(first.item)].transparent)
    CHECK(glm::length(glm::vec2(first.point - spot)) > 20.0f);
  const DropTarget t = dropTarget(*s, ray);
  CHECK_FALSE(t.onPart);
  CHECK(glm::length(glm::vec2(t.point) - glm::vec2(spot)) < 1.0f);
  dropPart(*s, defaultServices(), battery, t.point);
  REQUIRE(s->document->componentCount() == n + 1);
  const Aabb placed = partBounds(*s->document->device, s->document->state, n);
  const Vec3 centre = 0.5 * (placed.lo + placed.hi);
  CHECK(std::abs(centre.x() - spot.x) < 3.0);
  CHECK(std::abs(centre.y() - spot.y) < 3.0);
  // On the floor: its lowest point (the screws and standoffs under it included) 0.5 mm above it.
  const ComponentState& cs = s->document->state.components[size_t(n)];
  const Aabb local =
      axisRotation(cs.rotation).apply(s->document->device->components[size_t(n)].insideBounds());
  CHECK(cs.position.z() + local.lo.z() == Approx(inner.lo.z() + 0.5).margin(0.1));
  // ... and in conflict with nothing: the spot was free.
  for (const auto* i : s->analysis.issuesOf(n)) CHECK(i->kind != IssueKind::Layout);
}

TEST_CASE("a part dropped on the top of another rests on it") {
  auto s = test::openExample();
  const Device& dev = *s->document->device;
  const Aabb below = partBounds(dev, s->document->state, 3);
  const glm::vec3 top(float(0.5 * (below.lo.x() + below.hi.x())), float(0.5 * (below.lo.y() + below.hi.y())),
                      float(below.hi.z()));
  s->camera.setAngles(glm::radians(-90.0f), glm::radians(89.0f)); // straight down onto it
  const glm::vec3 px = s->camera.project(top + glm::vec3(0, 0, 0.01f));
  const DropTarget t = dropTarget(*s, s->camera.screenRay(px.x, px.y));
  if (t.part == 3) { // nothing above part03 along that ray
    CHECK(t.onPart);
    CHECK(t.point.z >= float(below.hi.z()) - 1.0f);
  } else {
    CHECK(t.part >= 0); // another part on top of it caught the ray
  }
}
