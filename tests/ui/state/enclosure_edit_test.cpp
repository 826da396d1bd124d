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

TEST_CASE("keep-out gizmo math: an arrow moves the whole box, a face handle only that face") {
  const Aabb b{Vec3(0, 0, 0), Vec3(10, 20, 30)};
  const Aabb moved = draggedKeepoutBounds(b, 0, -1, 5.0);
  CHECK(moved.lo.isApprox(Vec3(5, 0, 0)));
  CHECK(moved.hi.isApprox(Vec3(15, 20, 30)));
  const Aabb high = draggedKeepoutBounds(b, 1, 1, 4.0); // +y face out, -y face stays
  CHECK(high.lo.isApprox(Vec3(0, 0, 0)));
  CHECK(high.hi.isApprox(Vec3(10, 24, 30)));
  const Aabb low = draggedKeepoutBounds(b, 2, 0, -6.0); // -z face down, +z face stays
  CHECK(low.lo.isApprox(Vec3(0, 0, -6)));
  CHECK(low.hi.isApprox(Vec3(10, 20, 30)));
}

TEST_CASE("a general convex keep-out resized by a face scales about the opposite face") {
  auto s = test::openState(test::assetPath("devices/access-port.device.json"));
  // A wedge through the +x wall: its apex edge at x 30, its base at x 60, the full height.
  std::vector<Vec3> wedge;
  for (double z : {-5.0, 50.0})
    for (const Vec3& p : {Vec3(30, 0, z), Vec3(60, -10, z), Vec3(60, 10, z)}) wedge.push_back(p);
  const Enclosure& e0 = s->document->device->enclosure;
  auto e1 = withKeepout(e0, 0, wedge);
  REQUIRE(e1);
  // The -x face (the apex) dragged 10 mm further in: x scales about x 60, y and z stay.
  Aabb box = keepoutBounds(e1.value().keepouts()[0]);
  box.lo.x() -= 10;
  auto e2 = withKeepoutBounds(e1.value(), 0, box);
  REQUIRE(e2);
  const std::vector<Vec3>& pts = e2.value().keepouts()[0].points;
  REQUIRE(pts.size() == wedge.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    CHECK(pts[i].x() == Approx(wedge[i].x() == 30 ? 20.0 : 60.0));
    CHECK(pts[i].y() == Approx(wedge[i].y()));
    CHECK(pts[i].z() == Approx(wedge[i].z()));
  }
  // Flat, inside out, or no longer cutting into the hull: refused, naming the keep-out and why.
  Aabb flat = box;
  flat.hi.x() = flat.lo.x() + 0.5;
  auto r1 = withKeepoutBounds(e1.value(), 0, flat);
  REQUIRE_FALSE(r1);
  CHECK(r1.message().find("Keep-out 0") != std::string::npos);
  CHECK(r1.message().find("at least 1 mm") != std::string::npos);
  Aabb away = box;
  away.lo.x() += 100;
  away.hi.x() += 100;
  auto r2 = withKeepoutBounds(e1.value(), 0, away);
  REQUIRE_FALSE(r2);
  CHECK(r2.message().find("does not cut into") != std::string::npos);
}

TEST_CASE(
    "a keep-out dragged by its gizmo: one undo step per drag, redo, saved, red parts; refusals put back") {
  auto s = test::openState(test::assetPath("devices/access-port.device.json"));
  REQUIRE(s->analysis.valid);
  // A notch through the back (+y) wall above part b (x 16..46, y -10..10): clear of both parts.
  REQUIRE(addKeepout(*s, Vec3(31, 42, 0)));
  REQUIRE(s->analysis.valid);
  const int b = s->document->device->indexOf("b");
  const Aabb k0 = keepoutBounds(s->document->device->enclosure.keepouts()[0]);
  auto bounds = [&] { return keepoutBounds(s->document->device->enclosure.keepouts()[0]); };

  selectComponent(*s, b);
  selectKeepout(*s, 0);
  CHECK(s->selection.components.empty()); // a keep-out or parts, not both
  REQUIRE(s->gizmo.visible);
  CHECK(s->gizmo.keepout == 0);
  CHECK(s->gizmo.component == -1);
  CHECK(s->gizmo.boxLo == toGlm(k0.lo));
  CHECK(s->gizmo.boxHi == toGlm(k0.hi));
  CHECK(s->gizmo.faceCentre(3).y == Approx(k0.hi.y()));

  // The x arrow, 7.3 mm in two updates: 0.5 mm steps (as a part's arrows), not checked until the
  // release, one undo step.
  const size_t undos = s->history.undoCount();
  s->document->dirty = false;
  KeepoutDrag d;
  beginKeepoutDrag(*s, d, 0, 0, -1, 0.0f);
  updateKeepoutDrag(*s, d, -3.2f);
  updateKeepoutDrag(*s, d, -7.3f);
  CHECK(s->checkPending);
  CHECK(bounds().lo.x() == Approx(k0.lo.x() - 7.5));
  CHECK(s->gizmo.origin.x == Approx(0.5 * (k0.lo.x() + k0.hi.x()) - 7.5)); // the gizmo follows
  CHECK(s->history.undoCount() == undos);
  REQUIRE(endKeepoutDrag(*s, d));
  CHECK_FALSE(s->checkPending);
  CHECK(s->history.undoCount() == undos + 1);
  CHECK(s->history.undoLabel() == "Move keep-out 0");
  CHECK(s->document->dirty);
  CHECK(s->status.find("Moved keep-out 0") != std::string::npos);
  const Aabb k1 = bounds();
  CHECK(k1.hi.x() == Approx(k0.hi.x() - 7.5));
  CHECK(k1.lo.y() == Approx(k0.lo.y()));
  CHECK(k1.hi.z() == Approx(k0.hi.z()));
  CHECK(s->analysis.valid);
  // Saved in the device file as the spec's {"hull": [...]} and read back the same.
  auto r = reopen(*s, "keepout_drag");
  const Aabb kr = keepoutBounds(r->document->device->enclosure.keepouts()[0]);
  CHECK(kr.lo.isApprox(k1.lo, 1e-9));
  CHECK(kr.hi.isApprox(k1.hi, 1e-9));

  // The -y face handle 8 mm towards b: the +y face stays; b now lies in the keep-out wall: red.
  beginKeepoutDrag(*s, d, 0, 1, 0, 0.0f);
  updateKeepoutDrag(*s, d, -8.0f);
  REQUIRE(endKeepoutDrag(*s, d));
  const Aabb k2 = bounds();
  CHECK(k2.lo.y() == Approx(k1.lo.y() - 8.0));
  CHECK(k2.hi.y() == Approx(k1.hi.y()));
  CHECK(s->history.undoLabel() == "Resize keep-out 0");
  CHECK_FALSE(s->analysis.valid);
  CHECK(red(*s, b));

  // Undo: back to k1 and valid; redo: k2 and red again; undo once more.
  apply(*s, defaultServices(), Action::Undo);
  CHECK(bounds().lo.y() == Approx(k1.lo.y()));
  CHECK(s->analysis.valid);
  apply(*s, defaultServices(), Action::Redo);
  CHECK(bounds().lo.y() == Approx(k2.lo.y()));
  CHECK(red(*s, b));
  apply(*s, defaultServices(), Action::Undo);
  REQUIRE(s->analysis.valid);

  // Up 200 mm, off the hull: refused at the release, put back, no undo step, the reason said.
  const size_t steps = s->history.undoCount();
  beginKeepoutDrag(*s, d, 0, 2, -1, 0.0f);
  updateKeepoutDrag(*s, d, 200.0f);
  CHECK_FALSE(endKeepoutDrag(*s, d));
  CHECK(bounds().lo.isApprox(k1.lo));
  CHECK(s->history.undoCount() == steps);
  CHECK(s->statusIsError);
  CHECK(s->status.find("does not cut into") != std::string::npos);
  CHECK(s->status.find("put back") != std::string::npos);
  // The +y face dragged past the -y one: inside out, refused the same way.
  beginKeepoutDrag(*s, d, 0, 1, 1, 0.0f);
  updateKeepoutDrag(*s, d, -40.0f);
  CHECK_FALSE(endKeepoutDrag(*s, d));
  CHECK(bounds().hi.isApprox(k1.hi));
  CHECK(s->status.find("at least 1 mm") != std::string::npos);
  // Off the hull and back within the same drag: what counts is where it ends.
  beginKeepoutDrag(*s, d, 0, 2, -1, 0.0f);
  updateKeepoutDrag(*s, d, 200.0f);
  updateKeepoutDrag(*s, d, 2.0f);
  CHECK(endKeepoutDrag(*s, d));
  CHECK(bounds().lo.z() == Approx(k1.lo.z() + 2.0));
  CHECK(s->history.undoCount() == steps + 1);

  // Delete with the keep-out selected removes it (one undo step).
  selectKeepout(*s, 0);
  apply(*s, defaultServices(), Action::Delete);
  CHECK(s->document->device->enclosure.keepouts().empty());
  CHECK(s->selection.keepout == -1);
  CHECK_FALSE(s->gizmo.visible);
}
