// KiCad board import: hand-made boards whose every expected number is worked out in the comments,
// and (tag [kicad-demos], run by ctest's kicad_demos test) the real boards of Debian's kicad-demos.
#include "core/io/kicad_board.h"

#include "core/io/device_io.h"
#include "core/io/json.h"

#include "tests/test_common.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace mw;

namespace {

std::string board(const std::string& body, const std::string& thickness = "1.6") {
  return "(kicad_pcb (version 20211014) (generator pcbnew)\n  (general\n    (thickness " + thickness +
         ")\n  )\n" + body + "\n)\n";
}

// A 100 x 60 mm rectangle from (0,0) to (100,60): the component frame's origin is (50,30).
const char* kRect = "  (gr_rect (start 0 0) (end 100 60) (layer \"Edge.Cuts\") (width 0.1))\n";

BoardImport imported(const std::string& text, const KicadImportOptions& opt = {}) {
  auto r = importKicadBoard(text, "test.kicad_pcb", opt);
  INFO(r.message());
  REQUIRE(r);
  return std::move(r).value();
}

void checkBox(const Aabb& b, Vec3 lo, Vec3 hi) {
  for (int k = 0; k < 3; ++k) {
    CHECK(b.lo[k] == Approx(lo[k]).margin(1e-6));
    CHECK(b.hi[k] == Approx(hi[k]).margin(1e-6));
  }
}

std::string errorOf(const std::string& text) {
  auto r = importKicadBoard(text, "bad.kicad_pcb");
  REQUIRE_FALSE(r);
  return r.message();
}

} // namespace

TEST_CASE("kicad import: a rectangle outline is the board's box, the bottom face at z = 0", "[kicad]") {
  BoardImport b = imported(board(kRect));
  REQUIRE(b.component.boxes.size() == 1);
  checkBox(b.component.boxes[0].box, Vec3(-50, -30, 0), Vec3(50, 30, 1.6));
  CHECK(b.component.boxes[0].role == BoxRole::Body);
  CHECK(b.component.fasteners.empty());
  CHECK(b.component.mount); // no holes: the mount builder's screwless cradle
  CHECK(b.component.id == "test");
  CHECK(b.component.category == "board");
  CHECK(b.stats.mountingHoles == 0);
  CHECK(b.stats.volumeAdded() == Approx(0).margin(1e-9));

  BoardImport thick = imported(board(kRect, "2.4"));
  CHECK(thick.component.boxes[0].box.hi.z() == Approx(2.4));
}

TEST_CASE("kicad import: arcs count with their true extent, in both file styles", "[kicad]") {
  // Centre (0,0), radius 10, from -60 deg (5, -8.660254) through 30 deg (8.660254, 5) to 120 deg
  // (-5, 8.660254): the arc passes 0 deg (10, 0) and 90 deg (0, 10), neither an end nor the mid
  // point. With the two lines the outline spans x [-5, 10], y [-8.660254, 10].
  const std::string lines =
      "  (gr_line (start -5 8.660254) (end -5 -8.660254) (layer \"Edge.Cuts\") (width 0.1))\n"
      "  (gr_line (start -5 -8.660254) (end 5 -8.660254) (layer \"Edge.Cuts\") (width 0.1))\n";
  const std::string arc6 =
      "  (gr_arc (start 5 -8.660254) (mid 8.660254 5) (end -5 8.660254) (layer \"Edge.Cuts\") (width 0.1))\n";
  // KiCad 5 writes the centre as start, the first point as end and the sweep in degrees.
  const std::string arc5 =
      "  (gr_arc (start 0 0) (end 5 -8.660254) (angle 180) (layer Edge.Cuts) (width 0.1))\n";
  for (const std::string& arc : {arc6, arc5}) {
    BoardImport b = imported(board(lines + arc));
    CHECK(b.stats.outlineMin[0] == Approx(-5).margin(1e-5));
    CHECK(b.stats.outlineMin[1] == Approx(-8.660254).margin(1e-5));
    CHECK(b.stats.outlineMax[0] == Approx(10).margin(1e-5));
    CHECK(b.stats.outlineMax[1] == Approx(10).margin(1e-5));
    const Vec3 size = b.component.boxes[0].box.size();
    CHECK(size.x() == Approx(15).margin(1e-5));
    CHECK(size.y() == Approx(18.660254).margin(1e-5));
  }
  // The same arc the other way round (end and start swapped) is the same curve.
  BoardImport rev = imported(board(
      lines + "  (gr_arc (start -5 8.660254) (mid 8.660254 5) (end 5 -8.660254) (layer \"Edge.Cuts\"))\n"));
  CHECK(rev.stats.outlineMax[0] == Approx(10).margin(1e-5));
  CHECK(rev.stats.outlineMax[1] == Approx(10).margin(1e-5));

  // A circle of radius 5 around (10, 10) and a polygon reaching (30, -4).
  BoardImport c =
      imported(board("  (gr_circle (center 10 10) (end 15 10) (layer \"Edge.Cuts\"))\n"
                     "  (gr_poly (pts (xy 12 10) (xy 30 -4) (xy 12 12)) (layer \"Edge.Cuts\"))\n"));
  CHECK(c.stats.outlineMin[0] == Approx(5));
  CHECK(c.stats.outlineMin[1] == Approx(-4));
  CHECK(c.stats.outlineMax[0] == Approx(30));
  CHECK(c.stats.outlineMax[1] == Approx(15));
}

TEST_CASE("kicad import: footprint rotation, sides, courtyards and pads", "[kicad]") {
  const std::string fps =
      // At (50, 30) turned 90 deg: local (x, y) goes to (50 + y, 30 - x), so the courtyard
      // x [-4, 6], y [-1, 2] covers board x [49, 52], y [24, 34]; in the frame (x - 50, 30 - y):
      // x [-1, 2], y [-4, 6]. The model says 11 mm tall: z [1.6, 12.6].
      "  (footprint \"Custom:Thing\" (layer \"F.Cu\") (at 50 30 90)\n"
      "    (fp_rect (start -4 -1) (end 6 2) (layer \"F.CrtYd\") (width 0.05))\n"
      "    (model \"${KICAD6_3DMODEL_DIR}/Custom.3dshapes/Thing_H11mm.wrl\" (offset (xyz 0 0 0))))\n"
      // Bottom side at (20, 20): courtyard x [18, 22], y [19, 21] -> frame x [-32, -28], y [9, 11];
      // an 0805 resistor is 1 mm tall, hanging below the board: z [-1, 0].
      "  (footprint \"Resistor_SMD:R_0805_2012Metric\" (layer \"B.Cu\") (at 20 20)\n"
      "    (fp_line (start -2 -1) (end 2 -1) (layer \"B.CrtYd\") (width 0.05))\n"
      "    (fp_line (start 2 -1) (end 2 1) (layer \"B.CrtYd\") (width 0.05))\n"
      "    (fp_line (start 2 1) (end -2 1) (layer \"B.CrtYd\") (width 0.05))\n"
      "    (fp_line (start -2 1) (end -2 -1) (layer \"B.CrtYd\") (width 0.05))\n"
      "    (pad \"1\" smd rect (at -1 0) (size 1 1.2) (layers \"B.Cu\")))\n"
      // No courtyard: the pads' bounds. Square pad 1.6 at (80, 40), round pad 1.6 at (87.62, 47.62):
      // board x [79.2, 88.42], y [39.2, 48.42] -> frame x [29.2, 38.42], y [-18.42, -9.2]; a DIP is
      // 5 mm tall.
      "  (footprint \"Package_DIP:DIP-8_W7.62mm\" (layer \"F.Cu\") (at 80 40)\n"
      "    (pad \"1\" thru_hole rect (at 0 0) (size 1.6 1.6) (drill 0.8) (layers *.Cu))\n"
      "    (pad \"2\" thru_hole circle (at 7.62 7.62) (size 1.6 1.6) (drill 0.8) (layers *.Cu)))\n"
      // A logo and a copper-only shape (no courtyard, model or through-hole pad) make no box.
      "  (footprint \"Symbol:OSHW-Logo\" (layer \"F.Cu\") (at 10 10) (fp_poly (pts (xy 0 0) (xy 1 1) (xy 0 "
      "1)) (layer \"F.SilkS\")))\n"
      "  (footprint \"POLY\" (layer \"F.Cu\") (at 60 50) (pad \"1\" smd rect (at 0 0) (size 5 1) (layers "
      "\"F.Cu\")))\n";
  BoardImport b = imported(board(std::string(kRect) + fps));
  REQUIRE(b.component.boxes.size() == 4);
  checkBox(b.component.boxes[1].box, Vec3(-1, -4, 1.6), Vec3(2, 6, 12.6));
  checkBox(b.component.boxes[2].box, Vec3(-32, 9, -1), Vec3(-28, 11, 0));
  checkBox(b.component.boxes[3].box, Vec3(29.2, -18.42, 1.6), Vec3(38.42, -9.2, 6.6));
  CHECK(b.stats.footprints == 5);
  CHECK(b.stats.boxedFootprints == 3);
  CHECK(b.stats.skippedFootprints == 2);
  // Nothing merged (4 boxes <= 12): no volume added.
  CHECK(b.stats.volumeAdded() == Approx(0).margin(1e-6));
  CHECK(b.stats.volumeBefore == Approx(100 * 60 * 1.6 + 3 * 10 * 11 + 4 * 2 * 1 + 9.22 * 9.22 * 5));
}

TEST_CASE("kicad import: mounting holes become screws sized by their drill", "[kicad]") {
  const std::string fps =
      "  (footprint \"MountingHole:MountingHole_3.2mm_M3\" (layer \"F.Cu\") (at 5 5)\n"
      "    (pad \"\" np_thru_hole circle (at 0 0) (size 3.2 3.2) (drill 3.2) (layers *.Cu *.Mask)))\n"
      // A plated mounting hole with vias: one screw at the big drill.
      "  (footprint \"MountingHole:MountingHole_2.7mm_M2.5_Pad_Via\" (layer \"F.Cu\") (at 95 55)\n"
      "    (pad \"1\" thru_hole circle (at 0 0) (size 5 5) (drill 2.7) (layers *.Cu))\n"
      "    (pad \"1\" thru_hole circle (at 1.5 0) (size 0.7 0.7) (drill 0.4) (layers *.Cu)))\n"
      // Unplated holes in another footprint: 2.2 mm and up count, 2.0 mm does not.
      "  (footprint \"Custom:Bracket\" (layer \"F.Cu\") (at 50 30)\n"
      "    (fp_rect (start -10 -3) (end 10 3) (layer \"F.CrtYd\"))\n"
      "    (pad \"\" np_thru_hole circle (at -8 0) (size 2.2 2.2) (drill 2.2) (layers *.Cu))\n"
      "    (pad \"\" np_thru_hole circle (at 8 0) (size 2 2) (drill 2) (layers *.Cu)))\n";
  BoardImport b = imported(board(std::string(kRect) + fps));
  const auto& f = b.component.fasteners;
  REQUIRE(f.size() == 3);
  CHECK(b.stats.mountingHoles == 3);
  // Frame (x - 50, 30 - y); heads on the top face, through the board and 6.4 mm below it.
  CHECK(f[0].head.isApprox(Vec3(-45, 25, 1.6)));
  CHECK(f[0].radius == Approx(1.5)); // M3
  CHECK(f[0].dir.isApprox(Vec3(0, 0, -1)));
  CHECK(f[0].length == Approx(8.0));
  CHECK(f[1].head.isApprox(Vec3(45, -25, 1.6)));
  CHECK(f[1].radius == Approx(1.25)); // M2.5
  CHECK(f[2].head.isApprox(Vec3(-8, 0, 1.6)));
  CHECK(f[2].radius == Approx(1.0)); // M2
  CHECK(b.component.mount);
  // Mounting-hole footprints make no box; the bracket does.
  CHECK(b.component.boxes.size() == 2);

  CHECK(screwDiameterForDrill(3.2) == 3.0);
  CHECK(screwDiameterForDrill(3.0) == 2.5);
  CHECK(screwDiameterForDrill(4.3) == 4.0);
  CHECK(screwDiameterForDrill(2.2) == 2.0);
  CHECK(screwDiameterForDrill(1.0) == 0.0);
}

TEST_CASE("kicad import: connectors at the edge become ports pointing out of it", "[kicad]") {
  const std::string fps =
      // Crosses the right edge (x 96..100.5 against 100): access +x.
      "  (footprint \"Connector_USB:USB_Micro-B_Molex\" (layer \"F.Cu\") (at 99 30)\n"
      "    (fp_rect (start -3 -4) (end 1.5 4) (layer \"F.CrtYd\")))\n"
      // 1.0 mm from the bottom edge of the drawing (y 60, KiCad's y points down): access -y.
      "  (footprint \"Connector_PinHeader_2.54mm:PinHeader_1x02\" (layer \"F.Cu\") (at 50 58.5)\n"
      "    (fp_rect (start -2 -0.5) (end 2 0.5) (layer \"F.CrtYd\")))\n"
      // 1.2 mm from the top edge: a body box, not a port.
      "  (footprint \"Connector_JST:JST_XH_B2B\" (layer \"F.Cu\") (at 30 2.2)\n"
      "    (fp_rect (start -2 -1) (end 2 1) (layer \"F.CrtYd\")))\n"
      // Not a connector, at the edge: a body box.
      "  (footprint \"Capacitor_SMD:C_0805\" (layer \"F.Cu\") (at 1 30)\n"
      "    (fp_rect (start -1 -1) (end 1 1) (layer \"F.CrtYd\")))\n";
  BoardImport b = imported(board(std::string(kRect) + fps));
  REQUIRE(b.component.boxes.size() == 5);
  REQUIRE(b.access.size() == 5);
  CHECK(b.stats.ports == 2);
  CHECK(b.component.boxes[1].role == BoxRole::Port);
  REQUIRE(b.access[1]);
  CHECK(b.access[1]->dir.isApprox(Vec3(1, 0, 0)));
  CHECK(b.access[1]->clearance == Approx(1.0));
  checkBox(b.component.boxes[1].box, Vec3(46, -4, 1.6), Vec3(50.5, 4, 4.6)); // micro USB: 3 mm
  CHECK(b.component.boxes[2].role == BoxRole::Port);
  REQUIRE(b.access[2]);
  CHECK(b.access[2]->dir.isApprox(Vec3(0, -1, 0)));
  CHECK(b.component.boxes[3].role == BoxRole::Body);
  CHECK_FALSE(b.access[3]);
  CHECK(b.component.boxes[4].role == BoxRole::Body);

  // The JSON carries access on the port boxes only, as the spec writes it, and reads back.
  const json::Value j = boardImportToJson(b);
  const json::Value& boxes = *j.find("boxes");
  REQUIRE(boxes.size() == 5);
  const json::Value* acc = boxes[1].find("access");
  REQUIRE(acc);
  CHECK(acc->find("dir")->items()[0].asNumber() == 1);
  CHECK(acc->find("clearance")->asNumber() == 1.0);
  CHECK(boxes[1].find("role")->asString() == "port");
  CHECK(boxes[3].find("access") == nullptr);
  auto back = parseComponent(j, "component");
  INFO(back.message());
  REQUIRE(back);
  CHECK(back->boxes.size() == 5);
}

TEST_CASE("kicad import: a port must be able to reach out of the part", "[kicad]") {
  // A board with a notch in its bottom edge (KiCad y 40..60, x 40..60).
  const std::string notched =
      "  (gr_poly (pts (xy 0 0) (xy 100 0) (xy 100 60) (xy 60 60) (xy 60 40) (xy 40 40) (xy 40 "
      "60) (xy 0 60)) (layer \"Edge.Cuts\"))\n";
  const std::string fps =
      // 0.4 mm from the notch's edge but 20 mm inside the board's box: its access could not leave
      // the part, so it stays a body box.
      "  (footprint \"Connector_JST:JST_XH\" (layer \"F.Cu\") (at 50 39)\n"
      "    (fp_rect (start -5 -0.5) (end 5 0.6) (layer \"F.CrtYd\")))\n"
      // At the right edge, but another part stands out 3 mm further right: a body box too.
      "  (footprint \"Connector_JST:JST_XH\" (layer \"F.Cu\") (at 98.5 12)\n"
      "    (fp_rect (start -1.5 -2) (end 1.5 2) (layer \"F.CrtYd\")))\n"
      "  (footprint \"Custom:Overhang\" (layer \"F.Cu\") (at 99 22)\n"
      "    (fp_rect (start -4 -2) (end 4 2) (layer \"F.CrtYd\")))\n"
      // At the left edge with nothing beyond it: a port, access -x.
      "  (footprint \"Connector_JST:JST_XH\" (layer \"F.Cu\") (at 1.5 30)\n"
      "    (fp_rect (start -1.5 -2) (end 1.5 2) (layer \"F.CrtYd\")))\n";
  BoardImport b = imported(board(notched + fps));
  REQUIRE(b.component.boxes.size() == 5);
  CHECK(b.component.boxes[1].role == BoxRole::Body);
  CHECK(b.component.boxes[2].role == BoxRole::Body);
  CHECK(b.component.boxes[3].role == BoxRole::Body);
  CHECK(b.component.boxes[4].role == BoxRole::Port);
  REQUIRE(b.access[4]);
  CHECK(b.access[4]->dir.isApprox(Vec3(-1, 0, 0)));
  CHECK(b.stats.ports == 1);
  CHECK(b.stats.notes.size() >= 2);
}

TEST_CASE("kicad import: small boxes merge into at most maxBoxes, the added volume reported", "[kicad]") {
  std::string fps;
  // 6 x 7 = 42 resistors (1 mm tall) and one tall capacitor; two screws in the corners.
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 7; ++k)
      fps += "  (footprint \"Resistor_SMD:R_0603\" (layer \"" + std::string(k % 3 == 0 ? "B" : "F") +
             ".Cu\") (at " + std::to_string(15 + 12 * i) + " " + std::to_string(8 + 7 * k) +
             ")\n    (fp_rect (start -1.5 -0.8) (end 1.5 0.8) (layer \"F.CrtYd\")))\n";
  fps += "  (footprint \"Capacitor_THT:CP_Radial_D8.0mm_P3.50mm\" (layer \"F.Cu\") (at 90 30)\n"
         "    (fp_circle (center 0 0) (end 4.25 0) (layer \"F.CrtYd\")))\n";
  fps += "  (footprint \"MountingHole:MountingHole_3.2mm_M3\" (layer \"F.Cu\") (at 4 4)\n"
         "    (pad \"\" np_thru_hole circle (at 0 0) (size 3.2 3.2) (drill 3.2)))\n";
  fps += "  (footprint \"MountingHole:MountingHole_3.2mm_M3\" (layer \"F.Cu\") (at 96 56)\n"
         "    (pad \"\" np_thru_hole circle (at 0 0) (size 3.2 3.2) (drill 3.2)))\n";
  const std::string text = board(std::string(kRect) + fps);
  KicadImportOptions all;
  all.maxBoxes = 1000;
  BoardImport raw = imported(text, all);
  REQUIRE(raw.component.boxes.size() == 44);
  CHECK(raw.stats.volumeAdded() == Approx(0).margin(1e-6));
  // CP_Radial_D8.0mm: max(11, 2 D) = 16 mm tall, the courtyard circle's bounds.
  checkBox(raw.component.boxes[43].box, Vec3(35.75, -4.25, 1.6), Vec3(44.25, 4.25, 17.6));

  BoardImport b = imported(text);
  REQUIRE(b.component.boxes.size() <= 12);
  CHECK(b.stats.boxesBeforeMerge == 44);
  CHECK(b.stats.volumeAdded() > 0);
  std::vector<Aabb> merged;
  for (const auto& m : b.component.boxes) merged.push_back(m.box);
  CHECK(b.stats.volumeAfter == Approx(unionVolume(merged)));
  // Every original box lies inside one merged box: merging only ever grows the shape.
  for (const auto& o : raw.component.boxes) {
    bool inside = false;
    for (const auto& m : merged)
      inside |=
          (m.lo.array() <= o.box.lo.array() + 1e-9).all() && (m.hi.array() >= o.box.hi.array() - 1e-9).all();
    CHECK(inside);
  }
  // No merged box buries a screw: the corner holes stay clear of every part's box.
  for (const auto& f : b.component.fasteners)
    for (size_t k = 1; k < b.component.boxes.size(); ++k) {
      const Aabb& m = b.component.boxes[k].box;
      const bool covers =
          f.head.x() > m.lo.x() && f.head.x() < m.hi.x() && f.head.y() > m.lo.y() && f.head.y() < m.hi.y();
      CHECK_FALSE(covers);
    }
}

TEST_CASE("kicad import: union volume of boxes", "[kicad]") {
  CHECK(unionVolume({}) == 0);
  CHECK(unionVolume({Aabb(Vec3(0, 0, 0), Vec3(2, 2, 2))}) == Approx(8));
  // Two 2-cubes sharing a 1 x 2 x 2 slab: 8 + 8 - 4.
  CHECK(unionVolume({Aabb(Vec3(0, 0, 0), Vec3(2, 2, 2)), Aabb(Vec3(1, 0, 0), Vec3(3, 2, 2))}) == Approx(12));
  // A box inside another adds nothing; a disjoint one adds its own volume.
  CHECK(unionVolume({Aabb(Vec3(0, 0, 0), Vec3(4, 4, 4)), Aabb(Vec3(1, 1, 1), Vec3(2, 2, 2)),
                     Aabb(Vec3(10, 0, 0), Vec3(11, 1, 1))}) == Approx(65));
}

TEST_CASE("kicad import: heights from model names and the library table", "[kicad]") {
  auto h = [](const char* fp, const char* model) { return guessFootprintHeight(fp, model).height; };
  CHECK(h("Button_Switch_THT:SW_PUSH_6mm_H4.3mm", "") == Approx(4.3));
  CHECK(h("Custom:X", "${KICAD6_3DMODEL_DIR}/Foo.3dshapes/Relay_H15.5mm.wrl") == Approx(15.5));
  CHECK(h("Resistor_THT:R_Axial_DIN0207_L6.3mm_D2.5mm_P10.16mm_Horizontal", "") == Approx(2.5));
  CHECK(h("Capacitor_THT:CP_Axial_L18.0mm_D6.5mm_P25.00mm_Horizontal", "") == Approx(6.5));
  CHECK(h("Capacitor_THT:CP_Radial_D5.0mm_P2.00mm", "") == Approx(11));
  CHECK(h("Capacitor_THT:CP_Radial_D10.0mm_P5.00mm", "") == Approx(20));
  CHECK(h("LED_THT:LED_D5.0mm", "") == Approx(8.75));
  CHECK(h("Capacitor_THT:C_Disc_D5.1mm_W3.2mm_P5.00mm", "") == Approx(6.6));
  CHECK(h("Connector_Dsub:DSUB-9_Female_Horizontal", "") == Approx(12.6));
  CHECK(h("Connector_USB:USB_Micro-B_Molex-105017-0001", "") == Approx(3.0));
  CHECK(h("Connector_PinHeader_2.54mm:PinHeader_1x04_P2.54mm_Vertical", "") == Approx(8.5));
  CHECK(h("Package_DIP:DIP-8_W7.62mm_Socket", "") == Approx(8.0));
  CHECK(h("Package_TO_SOT_THT:TO-220-3_Vertical", "") == Approx(20));
  CHECK(h("Package_TO_SOT_THT:TO-92_Inline", "") == Approx(5.2));
  CHECK(h("Package_SO:SOIC-8_3.9x4.9mm_P1.27mm", "") == Approx(2.5));
  CHECK(h("Resistor_SMD:R_0603_1608Metric", "") == Approx(1.0));
  CHECK(h("MountingHole:MountingHole_3.2mm_M3", "") == 0);
  CHECK(h("Symbol:OSHW-Logo", "") == 0);
  CHECK(h("TestPoint:TestPoint_Pad_1.0x1.0mm", "") == 0);
  CHECK(h("mylib:Strange", "") == Approx(5.0)); // the stated default
  KicadImportOptions o;
  o.defaultHeight = 7;
  CHECK(guessFootprintHeight("mylib:Strange", "", o).height == 7);
  CHECK(guessFootprintHeight("Connector_Dsub:DSUB-9", "", o).rule == "library Connector_Dsub");
}

TEST_CASE("kicad import: bad files get one message naming the place", "[kicad]") {
  CHECK(errorOf(board("")) == "'bad.kicad_pcb': line 1, column 1: the board has no outline: no gr_line, "
                              "gr_arc, gr_rect, gr_circle or "
                              "gr_poly on layer Edge.Cuts");
  // Lines on other layers are no outline either.
  CHECK(errorOf(board("  (gr_line (start 0 0) (end 1 1) (layer \"F.SilkS\"))")).find("has no outline") !=
        std::string::npos);
  CHECK(
      errorOf("(kicad_sch (version 20211123))") ==
      "'bad.kicad_pcb': line 1, column 1: not a KiCad board: expected (kicad_pcb ...), got (kicad_sch ...)");
  CHECK(errorOf("(kicad_pcb (general (thickness 1.6)))").find("has no (version ...)") != std::string::npos);
  CHECK(errorOf("(kicad_pcb (version 20211014)\n  (gr_line (start 0 0) (end 1 1)\n") ==
        "'bad.kicad_pcb': not a readable KiCad board: line 2, column 3: unbalanced '(': this list is never "
        "closed "
        "(the file ends with 2 lists open)");
  CHECK(errorOf(board("  (gr_line (start 0 zero) (end 1 1) (layer \"Edge.Cuts\"))")) ==
        "'bad.kicad_pcb': line 5, column 21: start y: expected a number, got 'zero'");
  CHECK(errorOf(board("  (gr_line (start 0 0) (layer \"Edge.Cuts\"))")) ==
        "'bad.kicad_pcb': line 5, column 3: (gr_line ...) has no (end x y)");
  CHECK(errorOf(board(std::string(kRect) + "  (footprint \"X:Y\" (layer \"F.Cu\") (at 1 nan))")) ==
        "'bad.kicad_pcb': line 6, column 41: at y: expected a finite number, got 'nan'");
  CHECK(errorOf(board(std::string(kRect), "-1"))
            .find("line 3, column 5: thickness must be between 0 and 50 mm") != std::string::npos);
  CHECK(errorOf(std::string(5000, '(')).find("nested deeper than 100 levels") != std::string::npos);
  CHECK(errorOf(board("  (gr_line (start 5 0) (end 5 10) (layer \"Edge.Cuts\"))")).find("outline is flat") !=
        std::string::npos);
}

namespace {

// The demo boards' Edge.Cuts bounds (KiCad coordinates) and mounting holes, worked out
// independently of the importer: a regex pass over each file's top-level gr_* items on Edge.Cuts,
// arcs sampled at 20000 points (not the importer's exact extremes), the holes counted by hand from
// the footprint list (MountingHole footprints; none of these boards has an unplated hole of
// 2.2 mm or more elsewhere). StickHub's outline has rounded corners; microwave is a KiCad 5 file
// without footprints of parts.
struct Demo {
  const char* file;
  double minX, minY, maxX, maxY, thickness;
  int holes;
};
const Demo kDemos[] = {
    {"pic_programmer/pic_programmer.kicad_pcb", 73.66, 40.64, 233.68, 139.70, 1.6, 6},
    {"video/video.kicad_pcb", 53.594, 56.515, 365.633, 163.195, 1.6002, 0},
    {"complex_hierarchy/complex_hierarchy.kicad_pcb", 87.9, 51.8, 188.595, 131.826, 1.6, 0},
    {"ecc83/ecc83-pp.kicad_pcb", 121.285, 90.17, 173.355, 136.525, 1.6, 4},
    {"stickhub/StickHub.kicad_pcb", 141.75, 80.0, 158.25, 120.0, 1.6, 1},
    {"interf_u/interf_u.kicad_pcb", 79.375, 34.29, 194.945, 142.494, 1.6002, 0},
    {"flat_hierarchy/flat_hierarchy.kicad_pcb", 73.66, 40.64, 233.68, 139.70, 1.6, 6},
    {"microwave/microwave.kicad_pcb", 59.69, 81.28, 351.79, 201.93, 1.6, 0},
};

} // namespace

TEST_CASE("kicad import: the kicad-demos boards", "[.kicad-demos]") {
  const std::string dir = "/usr/share/kicad/demos/";
  REQUIRE(test::exists(dir)); // ctest's kicad_demos test skips (77) before this when it is absent
  for (const Demo& d : kDemos) {
    INFO(d.file);
    auto r = importKicadBoardFile(dir + d.file);
    INFO(r.message());
    REQUIRE(r);
    const BoardImport& b = *r;
    CHECK(b.stats.outlineMin[0] == Approx(d.minX).margin(0.1));
    CHECK(b.stats.outlineMin[1] == Approx(d.minY).margin(0.1));
    CHECK(b.stats.outlineMax[0] == Approx(d.maxX).margin(0.1));
    CHECK(b.stats.outlineMax[1] == Approx(d.maxY).margin(0.1));
    const Aabb& box = b.component.boxes.at(0).box;
    CHECK(box.size().x() == Approx(d.maxX - d.minX).margin(0.1));
    CHECK(box.size().y() == Approx(d.maxY - d.minY).margin(0.1));
    CHECK(box.lo.z() == 0);
    CHECK(box.hi.z() == Approx(d.thickness));
    CHECK(int(b.component.fasteners.size()) == d.holes);
    CHECK(b.component.mount);
    CHECK(b.component.boxes.size() <= 12);
    CHECK(b.stats.volumeAdded() >= -1e-6);
    for (size_t k = 0; k < b.access.size(); ++k)
      if (b.access[k]) {
        CHECK(b.component.boxes[k].role == BoxRole::Port);
        CHECK(std::abs(b.access[k]->dir.norm() - 1) < 1e-12);
      }
    auto back = parseComponent(boardImportToJson(b), "component");
    INFO(back.message());
    CHECK(back);
  }
}
