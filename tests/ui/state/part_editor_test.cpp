// The part editor on an AppState, as the panels and the workspace drive it: New Part, boxes added,
// moved and resized (fields and arrows), roles and access, screw presets, the loader's live
// verdict, undo and redo, Save into the user library, Edit on a shipped part (a copy), the
// shell's actions while it is open, a KiCad board dropped on the window, and a device that
// carries a full copy of a user part.
#include "tests/ui/ui_fixtures.h"

#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/io/user_library.h"
#include "ui/scene/part_editor_input.h"
#include "ui/scene/part_scene.h"
#include "ui/state/editing.h"
#include "ui/state/part_editor.h"

#include <filesystem>

using namespace mw;
using namespace mw::ui;
namespace fs = std::filesystem;

namespace {

// An empty workspace whose palette reads the shipped assets and a fresh user library.
std::unique_ptr<AppState> editorApp(const char* name) {
  auto s = std::make_unique<AppState>();
  s->camera.setViewport(1000, 800);
  s->library.assetsDir = test::assetPath("");
  s->library.userDir = test::uiTempDir(name) + "/components";
  reloadLibrary(*s);
  return s;
}

const PartInfo* paletteEntry(const AppState& s, const std::string& id, bool user) {
  for (const PartInfo& p : s.library.parts)
    if (p.id == id && p.user == user) return &p;
  return nullptr;
}

Highlight boxHighlight(const AppState& s, int box) {
  for (const SceneItem& it : s.partEditor.scene.items)
    if ((it.role == ItemRole::Component || it.role == ItemRole::Port) && it.sub == box) return it.highlight;
  return Highlight::None;
}

std::vector<std::string> jsonFiles(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// A 60 x 40 mm KiCad board with one M3 mounting hole (3.2 mm drill).
const char* kBoard = R"((kicad_pcb (version 20211014) (generator pcbnew)
  (general (thickness 1.6))
  (gr_rect (start 0 0) (end 60 40) (layer "Edge.Cuts") (width 0.1))
  (footprint "MountingHole:MountingHole_3.2mm_M3" (layer "F.Cu") (at 5 5)
    (pad "" np_thru_hole circle (at 0 0) (size 3.2 3.2) (drill 3.2) (layers *.Cu *.Mask)))
))";

} // namespace

TEST_CASE("part editor: New Part opens the part alone, boxes are added, moved, resized and undone") {
  auto s = editorApp("pe_boxes");
  REQUIRE(openNewPart(*s));
  PartEditorState& e = s->partEditor;
  REQUIRE(e.open);
  CHECK(e.draft.part.id == "my_part");
  CHECK(e.problem.empty());
  CHECK(e.dirty); // never saved
  CHECK(e.selection.is(PartItem::Box, 0));
  CHECK(e.gizmo.visible);
  REQUIRE(e.scene.items.size() == 1);
  CHECK_FALSE(e.scene.hasEnclosure());

  addPartBox(*s);
  REQUIRE(e.draft.part.boxes.size() == 2);
  CHECK(e.selection.is(PartItem::Box, 1));
  const Aabb added = e.draft.part.boxes[1].box;
  CHECK(added.lo.x() > e.draft.part.boxes[0].box.hi.x()); // beside the board, not in it
  CHECK(e.problem.empty());
  CHECK(e.history.undoLabel() == "Add box");

  // A numeric field that makes max <= min: the loader's message, the box red once not selected.
  Aabb flat = added;
  flat.hi.z() = flat.lo.z();
  setPartBox(*s, 1, flat);
  CHECK_THAT(e.problem, Catch::Contains("boxes[1].max: must exceed min on every axis"));
  CHECK(e.problemAt.kind == 1);
  CHECK(e.problemAt.index == 1);
  selectPartItem(*s, PartSelection{PartItem::Box, 0});
  CHECK(boxHighlight(*s, 1) == Highlight::Infeasible);
  CHECK(boxHighlight(*s, 0) == Highlight::Selected);
  // Undo brings the good box back, redo the bad one.
  REQUIRE(undoPartEdit(*s));
  CHECK(e.problem.empty());
  CHECK(e.draft.part.boxes[1].box.hi == added.hi);
  REQUIRE(redoPartEdit(*s));
  CHECK_FALSE(e.problem.empty());
  REQUIRE(undoPartEdit(*s));

  // The arrows: Move shifts the whole box, one undo step for the drag.
  selectPartItem(*s, PartSelection{PartItem::Box, 1});
  const size_t undos = e.history.undoCount();
  beginPartDrag(*s, 0, 0.0f);
  updatePartDrag(*s, 4.0f);
  updatePartDrag(*s, 10.2f); // snapped to 0.5 mm
  endPartDrag(*s);
  CHECK(e.history.undoCount() == undos + 1);
  CHECK(e.draft.part.boxes[1].box.lo.x() == Approx(added.lo.x() + 10.0));
  CHECK(e.draft.part.boxes[1].box.hi.x() == Approx(added.hi.x() + 10.0));
  CHECK(e.draft.part.boxes[1].box.lo.y() == added.lo.y());
  // Resize pulls the max face only, and never through the min face.
  setBoxHandleMode(*s, BoxHandleMode::Resize);
  CHECK(e.gizmo.origin.z == Approx(float(added.hi.z()))); // the widget sits on the max corner
  beginPartDrag(*s, 2, 0.0f);
  updatePartDrag(*s, 5.0f);
  endPartDrag(*s);
  CHECK(e.draft.part.boxes[1].box.hi.z() == Approx(added.hi.z() + 5.0));
  CHECK(e.draft.part.boxes[1].box.lo.z() == added.lo.z());
  beginPartDrag(*s, 2, 0.0f);
  updatePartDrag(*s, -1000.0f);
  endPartDrag(*s);
  CHECK(e.draft.part.boxes[1].box.hi.z() == Approx(added.lo.z() + kMinBoxSize));
  CHECK(e.problem.empty());
  // Back through all of it.
  while (undoPartEdit(*s)) {
  }
  CHECK(e.draft.part.boxes.size() == 1);
  CHECK((e.selection.kind != PartItem::Box || e.selection.index == 0));
}

TEST_CASE("part editor: roles, access and names; a body box loses its access") {
  auto s = editorApp("pe_roles");
  REQUIRE(openNewPart(*s));
  PartEditorState& e = s->partEditor;
  addPartBox(*s, BoxRole::Port);
  REQUIRE(e.draft.part.boxes[1].role == BoxRole::Port);
  setPartBoxName(*s, 1, "USB socket");
  AccessDraft a;
  a.dir = Vec3(0, -1, 0);
  a.clearance = 1.0;
  a.reach = 3.5;
  setPartBoxAccess(*s, 1, a);
  CHECK(e.problem.empty());
  // The scene shows the corridor the access keeps free (not pickable).
  const auto corridor = std::count_if(e.scene.items.begin(), e.scene.items.end(), [](const SceneItem& it) {
    return it.role == ItemRole::Other && it.transparent && !it.pickable;
  });
  CHECK(corridor == 1);
  const json::Value v = draftToJson(e.draft);
  const json::Value& port = (*v.find("boxes"))[1];
  CHECK(port.find("name")->asString() == "USB socket");
  CHECK(port.find("access")->find("reach")->asNumber() == 3.5);
  setPartBoxRole(*s, 1, BoxRole::Body);
  CHECK_FALSE(boxAccess(e.draft, 1));
  CHECK(boxName(e.draft, 1) == "USB socket");
  REQUIRE(undoPartEdit(*s)); // a port again, with its access
  CHECK(e.draft.part.boxes[1].role == BoxRole::Port);
  REQUIRE(boxAccess(e.draft, 1));
  CHECK(boxAccess(e.draft, 1)->dir == Vec3(0, -1, 0));
}

TEST_CASE("part editor: screws from presets, and one off every box is refused with the loader's message") {
  auto s = editorApp("pe_screws");
  REQUIRE(openNewPart(*s));
  PartEditorState& e = s->partEditor;
  addPartFastener(*s, 2); // M3
  REQUIRE(e.draft.part.fasteners.size() == 1);
  CHECK(e.selection.is(PartItem::Fastener, 0));
  CHECK(e.draft.part.fasteners[0].radius == 1.5);
  CHECK(e.history.undoLabel() == "Add M3 screw");
  CHECK(e.problem.empty());
  addPartFastener(*s, 0); // M2 on the board (the selected screw is not a box: box 0)
  CHECK(e.draft.part.fasteners.size() == 2);
  CHECK(e.draft.part.fasteners[1].radius == 1.0);

  Fastener off = e.draft.part.fasteners[0];
  off.head = Vec3(0, 60, 1.6);
  setPartFastener(*s, 0, off);
  CHECK_THAT(e.problem, Catch::Contains("fasteners[0]: outside every box of the part"));
  CHECK(e.problemAt.kind == 2);
  // Save is refused with that very message; nothing is written.
  Status st = savePart(*s);
  CHECK_FALSE(st);
  CHECK_THAT(st.message(), Catch::Contains("fasteners[0]: outside every box of the part"));
  CHECK(s->statusIsError);
  CHECK(jsonFiles(s->library.userDir).empty());
  // The arrows move a screw's head.
  REQUIRE(undoPartEdit(*s));
  selectPartItem(*s, PartSelection{PartItem::Fastener, 1});
  const Vec3 head = e.draft.part.fasteners[1].head;
  beginPartDrag(*s, 1, 0.0f);
  updatePartDrag(*s, 3.0f);
  endPartDrag(*s);
  CHECK(e.draft.part.fasteners[1].head.y() == Approx(head.y() + 3.0));
  removePartSelection(*s);
  CHECK(e.draft.part.fasteners.size() == 1);
}

TEST_CASE("part editor: Save writes the user library atomically and the part shows in My parts") {
  auto s = editorApp("pe_save");
  REQUIRE(openNewPart(*s));
  PartEditorState& e = s->partEditor;
  setPartName(*s, "Sensor bracket");
  setPartCategory(*s, "sensor");
  setPartMass(*s, 12.5);
  setPartRotations(*s, RotationSet::Axis24);
  setPartSlide(*s, Slide{Vec3(0, 0, -1), 4.0});
  setPartMount(*s, false);
  addPartFastener(*s, 1);
  REQUIRE(e.problem.empty());
  REQUIRE(savePart(*s));
  CHECK_FALSE(e.dirty);
  CHECK(e.path == s->library.userDir + "/my_part.json");
  CHECK(jsonFiles(s->library.userDir) == std::vector<std::string>{"my_part.json"});
  // No temporary left behind by the atomic write.
  CHECK(std::distance(fs::directory_iterator(s->library.userDir), fs::directory_iterator()) == 1);

  auto back = readDraftFile(e.path);
  REQUIRE(back);
  CHECK(json::write(draftToJson(*back)) == json::write(draftToJson(e.draft)));
  CHECK(back->part.name == "Sensor bracket");
  CHECK(back->part.massGrams == std::optional<double>(12.5));
  REQUIRE(back->part.slide);
  CHECK(back->part.slide->length == 4.0);
  CHECK(back->part.rotations == RotationSet::Axis24);
  CHECK_FALSE(back->part.mount);

  const PartInfo* mine = paletteEntry(*s, "my_part", true);
  REQUIRE(mine);
  CHECK(mine->name == "Sensor bracket");
  CHECK(mine->category == "sensor");
  CHECK(mine->fastenerCount == 1);

  // Saving again overwrites the same file; a second New Part gets an id of its own.
  setPartName(*s, "Sensor bracket v2");
  REQUIRE(savePart(*s));
  CHECK(jsonFiles(s->library.userDir) == std::vector<std::string>{"my_part.json"});
  REQUIRE(closePartEditor(*s));
  REQUIRE(openNewPart(*s));
  CHECK(s->partEditor.draft.part.id == "my_part_2");
  // Taking the first part's id is refused at Save, naming the id.
  setPartId(*s, "my_part");
  Status st = savePart(*s);
  CHECK_FALSE(st);
  CHECK_THAT(st.message(), Catch::Contains("id 'my_part' is already used"));
  setPartId(*s, "my_part_2");
  REQUIRE(savePart(*s));
  CHECK(jsonFiles(s->library.userDir) == std::vector<std::string>{"my_part.json", "my_part_2.json"});
}

TEST_CASE("part editor: Edit on a shipped part edits a copy in My parts, the shipped file untouched") {
  auto s = editorApp("pe_copy");
  const PartInfo* uno = paletteEntry(*s, "arduino_uno", false);
  REQUIRE(uno);
  const std::string shippedPath = uno->path;
  auto shipped = readFile(shippedPath);
  REQUIRE(shipped);
  REQUIRE(openPartEditor(*s, *uno));
  PartEditorState& e = s->partEditor;
  CHECK(e.draft.part.id == "arduino_uno");
  CHECK(e.path == s->library.userDir + "/arduino_uno.json");
  CHECK_FALSE(e.dirty);
  CHECK(e.problem.empty());
  REQUIRE(paletteEntry(*s, "arduino_uno", true)); // in My parts at once
  addPartBox(*s);
  REQUIRE(savePart(*s));
  CHECK(readFile(shippedPath).value() == shipped.value());
  // A second copy of the same part gets an id and a name of its own.
  REQUIRE(closePartEditor(*s));
  const PartInfo* again = paletteEntry(*s, "arduino_uno", false);
  REQUIRE(again);
  REQUIRE(openPartEditor(*s, *again));
  CHECK(s->partEditor.draft.part.id == "arduino_uno_2");
  CHECK_THAT(s->partEditor.draft.part.name, Catch::EndsWith("(2)"));
  CHECK(jsonFiles(s->library.userDir) == std::vector<std::string>{"arduino_uno.json", "arduino_uno_2.json"});
  // Edit on a user part edits that very file.
  REQUIRE(closePartEditor(*s));
  const PartInfo* mine = paletteEntry(*s, "arduino_uno", true);
  REQUIRE(mine);
  REQUIRE(openPartEditor(*s, *mine));
  CHECK(s->partEditor.path == s->library.userDir + "/arduino_uno.json");
  CHECK(s->partEditor.draft.part.boxes.size() == readDraftFile(mine->path)->part.boxes.size());
}

TEST_CASE("part editor: the shell's actions act on the part while it is open") {
  auto s = test::openExample();
  s->library.assetsDir = test::assetPath("");
  s->library.userDir = test::uiTempDir("pe_actions") + "/components";
  reloadLibrary(*s);
  const DocumentServices sv = defaultServices();
  selectComponent(*s, 2);
  const size_t designItems = s->scene.items.size();
  const glm::vec3 designTarget = s->camera.target();
  const size_t designUndos = s->history.undoCount();
  REQUIRE(openNewPart(*s));
  // The design is untouched underneath; the editor has its own scene.
  CHECK(s->scene.items.size() == designItems);
  CHECK(s->partEditor.scene.items.size() == 1);

  addPartBox(*s);
  CHECK(isEnabled(*s, sv, Action::Undo));
  apply(*s, sv, Action::Undo); // the part's undo, not the design's
  CHECK(s->partEditor.draft.part.boxes.size() == 1);
  CHECK(s->history.undoCount() == designUndos);
  apply(*s, sv, Action::Redo);
  CHECK(s->partEditor.draft.part.boxes.size() == 2);
  apply(*s, sv, Action::Delete); // the selected box
  CHECK(s->partEditor.draft.part.boxes.size() == 1);
  CHECK_FALSE(isEnabled(*s, sv, Action::Automatic));
  CHECK(std::string(disabledReason(*s, sv, Action::Automatic)) == "Close the part editor first");
  CHECK_FALSE(isEnabled(*s, sv, Action::Plan));
  apply(*s, sv, Action::FileSave); // Ctrl+S saves the part
  CHECK(fs::exists(s->library.userDir + "/my_part.json"));
  CHECK_FALSE(s->partEditor.dirty);
  // A palette drop while editing does not reach the hidden design.
  const int parts = s->document->componentCount();
  dropPart(*s, sv, *paletteEntry(*s, "my_part", true), glm::vec3(0.0f));
  CHECK(s->document->componentCount() == parts);

  // Closing with unsaved changes asks first; Discard gives the workspace back as it was.
  addPartBox(*s);
  CHECK_FALSE(closePartEditor(*s));
  CHECK(s->partEditor.confirmClose);
  CHECK(s->partEditor.open);
  answerPartDiscard(*s, true);
  CHECK_FALSE(s->partEditor.open);
  CHECK(s->camera.target() == designTarget);
  CHECK(s->scene.items.size() == designItems);
  CHECK(selectedComponent(*s) == 2);
  CHECK(s->gizmo.visible); // the design's widget on its selected part again
  CHECK(isEnabled(*s, sv, Action::Automatic));
}

TEST_CASE("part editor: Quit with an unsaved part asks about the part first") {
  auto s = editorApp("pe_quit");
  const DocumentServices sv = defaultServices();
  REQUIRE(openNewPart(*s));
  apply(*s, sv, Action::Quit);
  CHECK(s->partEditor.confirmClose);
  CHECK_FALSE(s->quitRequested);
  answerPartDiscard(*s, false); // Cancel: keep editing
  CHECK(s->partEditor.open);
  CHECK_FALSE(s->quitRequested);
  apply(*s, sv, Action::Quit);
  answerPartDiscard(*s, true);
  CHECK_FALSE(s->partEditor.open);
  CHECK(s->quitRequested);
}

TEST_CASE("part editor: a click picks a box, an arrow drag through the pointer moves it") {
  auto s = editorApp("pe_pointer");
  REQUIRE(openNewPart(*s));
  addPartBox(*s);
  PartEditorState& e = s->partEditor;
  const Rect ws{0, 0, 1000, 800};
  // Click the middle of box 0 (the board): it is selected.
  const Aabb board = e.draft.part.boxes[0].box;
  const glm::vec2 at(s->camera.project(toGlm(0.5 * (board.lo + board.hi)) + glm::vec3(0, 0, 0.8f)));
  WorkspaceInput in;
  PointerState p;
  p.pos = at;
  p.pressed[0] = p.down[0] = true;
  handlePartEditorPointer(*s, in, p, ws);
  p.pressed[0] = p.down[0] = false;
  p.released[0] = true;
  handlePartEditorPointer(*s, in, p, ws);
  CHECK(e.selection.is(PartItem::Box, 0));

  // Drag the x arrow of box 0 by 12 mm.
  REQUIRE(e.gizmo.visible);
  const glm::vec3 grab = e.gizmo.origin + 0.7f * e.gizmo.length * axisVector(0);
  const glm::vec2 start(s->camera.project(grab)), end(s->camera.project(grab + glm::vec3(12, 0, 0)));
  p = PointerState{};
  p.pos = start;
  p.pressed[0] = p.down[0] = true;
  handlePartEditorPointer(*s, in, p, ws);
  REQUIRE(in.gesture == Gesture::Handle);
  p.pressed[0] = false;
  p.delta = end - start;
  p.pos = end;
  handlePartEditorPointer(*s, in, p, ws);
  p.delta = glm::vec2(0);
  p.down[0] = false;
  p.released[0] = true;
  handlePartEditorPointer(*s, in, p, ws);
  CHECK(in.gesture == Gesture::None);
  CHECK(e.draft.part.boxes[0].box.lo.x() - board.lo.x() == Approx(12.0).margin(1.0));
  CHECK(e.draft.part.boxes[0].box.lo.y() == board.lo.y());
}

TEST_CASE("part editor: a KiCad board dropped on the window lands in My parts with the import summary") {
  auto s = editorApp("pe_kicad");
  const std::string dir = test::uiTempDir("pe_kicad_boards");
  const std::string path = dir + "/sensor.kicad_pcb";
  REQUIRE(writeFileAtomic(path, kBoard));
  CHECK(isKicadBoardPath(path));
  CHECK(isKicadBoardPath("/x/B.KiCad_PCB"));
  CHECK_FALSE(isKicadBoardPath("/x/b.kicad_pro"));
  auto saved = importBoardToLibrary(*s, path);
  INFO(s->status);
  REQUIRE(saved);
  CHECK_FALSE(s->statusIsError);
  CHECK_THAT(s->status, Catch::StartsWith("imported sensor.kicad_pcb: board 60 x 40 x 1.6 mm"));
  CHECK_THAT(s->status, Catch::Contains("1 fasteners"));
  const PartInfo* part = paletteEntry(*s, "sensor", true);
  REQUIRE(part);
  CHECK(part->fastenerCount == 1);
  // The same board again: a second part with an id of its own (the library keeps both).
  REQUIRE(importBoardToLibrary(*s, path));
  CHECK(paletteEntry(*s, "sensor_2", true));
  CHECK(s->library.problems.empty());
  // A broken file: one message naming the place; nothing saved.
  const std::string broken = dir + "/broken.kicad_pcb";
  REQUIRE(writeFileAtomic(broken, "(kicad_pcb (version 20211014)\n  (gr_line (start 0 0) (end 1 1)\n"));
  CHECK_FALSE(importBoardToLibrary(*s, broken));
  CHECK(s->statusIsError);
  CHECK_THAT(s->status, Catch::Contains("line"));
  CHECK(s->status.find('\n') == std::string::npos);
  CHECK(jsonFiles(s->library.userDir).size() == 2);
}

TEST_CASE("part editor: a device with a user part carries a full copy and opens without the library") {
  auto s = editorApp("pe_device");
  REQUIRE(openNewPart(*s));
  setPartName(*s, "Bracket");
  setPartCategory(*s, "sensor");
  setPartMass(*s, 9.0);
  addPartFastener(*s, 2);
  addPartBox(*s, BoxRole::Port);
  setPartBoxName(*s, 1, "jack");
  REQUIRE(savePart(*s));
  const PartDraft saved = s->partEditor.draft;
  REQUIRE(closePartEditor(*s));

  const DocumentServices sv = defaultServices();
  PartInfo box;
  box.kind = PartKind::Enclosure;
  box.path = "builtin:box";
  box.name = "Box";
  dropPart(*s, sv, box, glm::vec3(0.0f));
  const PartInfo* mine = paletteEntry(*s, "my_part", true);
  REQUIRE(mine);
  dropPart(*s, sv, *mine, glm::vec3(0.0f));
  REQUIRE(s->document->componentCount() == 1);
  const std::string project = test::uiTempDir("pe_device_project") + "/p.design.json";
  REQUIRE(saveDocument(*s->document, project));

  fs::remove_all(s->library.userDir); // another machine: no user library
  auto doc = openDocument(project);
  INFO(doc.message());
  REQUIRE(doc);
  REQUIRE(doc->componentCount() == 1);
  const Component& c = doc->device->components[0];
  CHECK(c.id == "my_part");
  CHECK(c.name == "Bracket");
  CHECK(c.category == "sensor");
  CHECK(c.massGrams == std::optional<double>(9.0));
  CHECK(c.mount == saved.part.mount);
  CHECK(c.rotations == saved.part.rotations);
  REQUIRE(c.boxes.size() == saved.part.boxes.size());
  for (size_t i = 0; i < c.boxes.size(); ++i) {
    CHECK(c.boxes[i].box.lo == saved.part.boxes[i].box.lo);
    CHECK(c.boxes[i].box.hi == saved.part.boxes[i].box.hi);
    CHECK(c.boxes[i].role == saved.part.boxes[i].role);
  }
  REQUIRE(c.fasteners.size() == 1);
  CHECK(c.fasteners[0].head == saved.part.fasteners[0].head);
  CHECK(c.fasteners[0].radius == saved.part.fasteners[0].radius);
  // The device file itself holds the whole component object.
  auto text = readFile(devicePathFor(project));
  REQUIRE(text);
  CHECK_THAT(*text, Catch::Contains("\"mass_g\""));
  CHECK_THAT(*text, Catch::Contains("\"Bracket\""));
}
