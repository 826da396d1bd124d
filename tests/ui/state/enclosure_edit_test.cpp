// Issue 11 and 12 in the GUI's logic: a placed part's port access turned on, off and around in
// the inspector (undoable, drawn as a corridor on the selected part, red when it fails, kept in the
// saved device file), keep-out boxes added from the palette, moved and resized (undoable, saved),
// and a part dropped into a keep-out pushed out.
#include "tests/ui/ui_fixtures.h"

#include "core/io/device_io.h"
#include "ui/state/editing.h"
#include "ui/state/enclosure_edit.h"

#include <algorithm>
#include <filesystem>

using namespace mw;
using namespace mw::ui;

namespace {

std::vector<const SceneItem*> itemsOf(const Scene& scene, ItemRole role, int owner = -2) {
  std::vector<const SceneItem*> out;
  for (const auto& it : scene.items)
    if (it.role == role && (owner == -2 || it.owner == owner)) out.push_back(&it);
  return out;
}

bool red(const AppState& s, int c) {
  return std::find(s.infeasibleComponents.begin(), s.infeasibleComponents.end(), c) !=
         s.infeasibleComponents.end();
}

std::unique_ptr<AppState> reopen(AppState& s, const std::string& name) {
  const std::string path = test::uiTempDir(name.c_str()) + "/robot.design.json";
  REQUIRE(saveDocument(*s.document, path));
  return test::openState(path);
}

} // namespace

TEST_CASE("a port's access in the inspector: corridor on the selected part, red when blocked, undo, saved") {
  auto s = test::openState(test::assetPath("devices/access-port.device.json"));
  REQUIRE(s->analysis.valid);
  const int b = s->document->device->indexOf("b");
  REQUIRE(b >= 0);
  // One corridor, the checker's (port box grown by 1 mm, swept out through the +x wall), hidden
  // until the part is selected.
  auto corridors = itemsOf(s->scene, ItemRole::Corridor, b);
  REQUIRE(corridors.size() == 1);
  CHECK_FALSE(corridors[0]->visible);
  glm::vec3 lo, hi;
  corridors[0]->bounds(lo, hi);
  CHECK(hi.x >= 52.0f - 1e-3f); // reaches the outside of the hull (x = 52)
  CHECK(hi.y - lo.y == Approx(8.0 + 2.0).margin(1e-3));
  CHECK(corridors[0]->color == corridorColor());
  selectComponent(*s, b);
  CHECK(itemsOf(s->scene, ItemRole::Corridor, b)[0]->visible);

  // Turned to -x, the corridor runs through the part's own body and through part a: red, with the
  // checker's access reason, and the corridor drawn red.
  Access back = *s->document->device->components[size_t(b)].boxes[1].access;
  back.dir = Vec3(-1, 0, 0);
  REQUIRE(setPortAccess(*s, b, 1, back));
  CHECK_FALSE(s->analysis.valid);
  CHECK(red(*s, b));
  const auto issues = s->analysis.issuesOf(b);
  CHECK(std::any_of(issues.begin(), issues.end(),
                    [](const Infeasibility* i) { return i->kind == IssueKind::Access; }));
  CHECK(itemsOf(s->scene, ItemRole::Corridor, b)[0]->color == blockedCorridorColor());
  CHECK(itemsOf(s->scene, ItemRole::Corridor, b)[0]->visible); // still selected

  apply(*s, defaultServices(), Action::Undo);
  CHECK(s->analysis.valid);
  CHECK(s->document->device->components[size_t(b)].boxes[1].access->dir.isApprox(Vec3(1, 0, 0)));

  // A body box has no access; a diagonal direction is refused; neither is an undo step.
  const size_t steps = s->history.undoCount();
  Access diag = back;
  diag.dir = Vec3(1, 1, 0).normalized();
  CHECK_FALSE(setPortAccess(*s, b, 1, diag));
  CHECK_FALSE(setPortAccess(*s, b, 0, back));
  CHECK(s->history.undoCount() == steps);

  // Off: no corridor, and the saved device has no access on that port; on again as +y: saved so.
  REQUIRE(setPortAccess(*s, b, 1, std::nullopt));
  CHECK(itemsOf(s->scene, ItemRole::Corridor, b).empty());
  CHECK_FALSE(reopen(*s, "access_off")->document->device->components[size_t(b)].boxes[1].access);
  Access side = back;
  side.dir = Vec3(0, 1, 0);
  REQUIRE(setPortAccess(*s, b, 1, side));
  auto r = reopen(*s, "access_y");
  const auto& a = r->document->device->components[size_t(b)].boxes[1].access;
  REQUIRE(a);
  CHECK(a->dir.isApprox(Vec3(0, 1, 0)));
  CHECK(a->clearance == Approx(1.0));
}

TEST_CASE("a keep-out box from the palette: drawn, moved and resized, undone, saved") {
  auto s = test::openState(test::assetPath("devices/access-port.device.json"));
  REQUIRE(s->document->device->enclosure.keepouts().empty());
  // Dropped near the front (-y) wall: a notch through that wall and the full height.
  dropPart(*s, defaultServices(), keepoutPaletteEntry(), glm::vec3(-30.0f, -35.0f, 0.0f));
  const Enclosure& e = s->document->device->enclosure;
  REQUIRE(e.keepouts().size() == 1);
  const Aabb k0 = keepoutBounds(e.keepouts()[0]);
  CHECK(k0.lo.y() < -42.0); // past the front wall
  CHECK(k0.lo.z() < 0.0);
  CHECK(k0.hi.z() > 44.0);
  CHECK(k0.lo.x() < -30.0);
  CHECK(k0.hi.x() > -30.0);
  CHECK(itemsOf(s->scene, ItemRole::Keepout).size() == 1);
  CHECK(s->document->dirty);
  CHECK(s->status.find("keep-out 0") != std::string::npos);

  // Moved 10 mm in x and made 5 mm deeper in y: one undo step each.
  Aabb moved = k0;
  moved.lo.x() += 10;
  moved.hi.x() += 10;
  moved.hi.y() += 5;
  REQUIRE(setKeepoutBounds(*s, 0, moved));
  const Aabb k1 = keepoutBounds(s->document->device->enclosure.keepouts()[0]);
  CHECK(k1.lo.isApprox(moved.lo));
  CHECK(k1.hi.isApprox(moved.hi));
  // A keep-out moved wholly outside the hull is refused (the enclosure's rule), nothing recorded.
  const size_t steps = s->history.undoCount();
  Aabb away = moved;
  away.lo.x() += 500;
  away.hi.x() += 500;
  CHECK_FALSE(setKeepoutBounds(*s, 0, away));
  CHECK(s->history.undoCount() == steps);
  CHECK_FALSE(s->status.empty());

  // Saved and reopened: the same keep-out.
  auto r = reopen(*s, "keepout");
  REQUIRE(r->document->device->enclosure.keepouts().size() == 1);
  const Aabb k2 = keepoutBounds(r->document->device->enclosure.keepouts()[0]);
  CHECK(k2.lo.isApprox(moved.lo));
  CHECK(k2.hi.isApprox(moved.hi));

  apply(*s, defaultServices(), Action::Undo); // the move
  CHECK(keepoutBounds(s->document->device->enclosure.keepouts()[0]).lo.isApprox(k0.lo));
  apply(*s, defaultServices(), Action::Undo); // the add
  CHECK(s->document->device->enclosure.keepouts().empty());
  CHECK(itemsOf(s->scene, ItemRole::Keepout).empty());
  apply(*s, defaultServices(), Action::Redo);
  REQUIRE(s->document->device->enclosure.keepouts().size() == 1);
  REQUIRE(removeKeepout(*s, 0));
  CHECK(s->document->device->enclosure.keepouts().empty());
}

TEST_CASE("a part dropped into a keep-out is pushed out of its wall, with a message") {
  auto s = test::openState(test::assetPath("devices/access-port.device.json"));
  // A notch through the back (+y) wall, x -10..30.
  REQUIRE(addKeepout(*s, Vec3(10, 35, 0)));
  // A copy: adding a component replaces the document's Device (copy on write).
  const Keepout K = s->document->device->enclosure.keepouts()[0];
  Component c = s->document->device->components[0]; // a 40 x 30 x 10 box
  c.id = "dropped";
  c.lock = Lock{};
  const glm::vec3 at(10.0f, 30.0f, 0.0f); // in the notch
  auto added = addComponent(*s->document, c, at);
  REQUIRE(added);
  const ComponentState& cs = s->document->state.components[size_t(added.value())];
  const Aabb local = axisRotation(cs.rotation).apply(c.insideBounds());
  const Aabb world{local.lo + cs.position, local.hi + cs.position};
  const Aabb& wall = K.wall.bounds;
  const bool clear = world.hi.x() <= wall.lo.x() || world.lo.x() >= wall.hi.x() ||
                     world.hi.y() <= wall.lo.y() || world.lo.y() >= wall.hi.y();
  CHECK(clear);
  CHECK(s->document->dropNotice.find("out of keep-out 0") != std::string::npos);

  // A part too large to go anywhere beside it is refused.
  Component big = c;
  big.id = "big";
  for (auto& b : big.boxes) b.box = Aabb{Vec3(-48, -38, 0), Vec3(48, 38, 20)};
  CHECK_FALSE(addComponent(*s->document, big, at));
}

#ifdef MW_UI_WITH_EXPORT
namespace {
// A closed U-shaped prism (60 x 40 x 30 mm, a 20 x 25 mm notch in the top edge), ASCII STL.
std::string writeUShape(const std::string& dir) {
  const double P[10][2] = {{0, 0},   {20, 0},  {40, 0},  {60, 0},  {60, 40},
                           {40, 40}, {40, 15}, {20, 15}, {20, 40}, {0, 40}};
  const int cap[][3] = {{0, 1, 7}, {0, 7, 8}, {0, 8, 9}, {1, 2, 6},
                        {1, 6, 7}, {3, 4, 5}, {3, 5, 6}, {3, 6, 2}};
  const double h = 30;
  std::string s = "solid u\n";
  auto tri = [&](Vec3 a, Vec3 b, Vec3 c) {
    const Vec3 n = (b - a).cross(c - a).normalized();
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "facet normal %g %g %g\nouter loop\nvertex %g %g %g\nvertex %g %g %g\nvertex %g %g "
                  "%g\nendloop\nendfacet\n",
                  n.x(), n.y(), n.z(), a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), c.x(), c.y(), c.z());
    s += buf;
  };
  auto v = [&](int i, double z) { return Vec3(P[i][0], P[i][1], z); };
  for (const auto& t : cap) {
    tri(v(t[0], h), v(t[1], h), v(t[2], h));
    tri(v(t[0], 0), v(t[2], 0), v(t[1], 0));
  }
  for (int i = 0; i < 10; ++i) {
    const int j = (i + 1) % 10;
    tri(v(i, 0), v(j, 0), v(j, h));
    tri(v(i, 0), v(j, h), v(i, h));
  }
  s += "endsolid u\n";
  const std::string path = dir + "/u-shape.stl";
  std::FILE* f = std::fopen(path.c_str(), "w");
  REQUIRE(f);
  std::fputs(s.c_str(), f);
  std::fclose(f);
  return path;
}
} // namespace

TEST_CASE("a concave mesh dropped on the window is decomposed once, on a worker, and is one undo step") {
  AppState s;
  s.camera.setViewport(1000, 800);
  const std::string path = writeUShape(test::uiTempDir("ushape"));
  startEnclosureImport(s, path);
  CHECK(s.meshImport.task.active()); // started, not done inline
  CHECK_FALSE(s.document);
  test::pump(s);
  REQUIRE(s.document);
  REQUIRE(s.document->device);
  const Enclosure& e = s.document->device->enclosure;
  CHECK(e.keepouts().size() >= 1); // the notch
  CHECK(itemsOf(s.scene, ItemRole::Keepout).size() == e.keepouts().size());
  CHECK(s.status.find("keep-out") != std::string::npos);
  CHECK_FALSE(s.meshImport.task.active());
  CHECK(s.history.undoCount() == 1);
}
#endif
