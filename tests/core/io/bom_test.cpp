// The bill of materials (issue 16, item 17).
#include "core/io/bom.h"
#include "core/io/device_io.h"
#include "tests/test_common.h"

#include <catch2/catch.hpp>

#include <sstream>

using namespace mw;

namespace {

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
    } else if (c == '\n') {
      row.push_back(field);
      rows.push_back(row);
      row.clear();
      field.clear();
    } else {
      field += c;
    }
  }
  return rows;
}

} // namespace

TEST_CASE("BOM: same parts in one line with a count, screws by size, printed bodies") {
  auto dev = readDeviceFile(test::assetPath("devices/example-n8.device.json"));
  REQUIRE(dev);
  // Two copies of part01 as the app names them, and a name with a comma.
  Device d = dev.value();
  Component copy = d.components[1];
  copy.id = d.components[1].id + "_2";
  d.components.push_back(copy);
  d.components[0].name = "Board, \"rev B\"";
  const BillOfMaterials bom = billOfMaterials(d);
  REQUIRE(bom.lines.size() == d.components.size() - 1);
  const BomLine& two = bom.lines[1];
  CHECK(two.count() == 2);
  CHECK(two.part == d.components[1].id);
  CHECK(two.ids == std::vector<std::string>{d.components[1].id, copy.id});
  int screws = 0;
  for (const auto& c : d.components) screws += int(c.fasteners.size());
  int counted = 0;
  for (const auto& s : bom.screws) {
    counted += s.count;
    CHECK(s.size().rfind("M", 0) == 0);
    CHECK(s.size().find(" x ") != std::string::npos);
  }
  CHECK(counted == screws);
  const auto rows = parseCsv(bomCsv(bom));
  REQUIRE(rows.size() == 1 + bom.lines.size() + bom.screws.size() + 1 + (bom.lids > 0 ? 1 : 0));
  CHECK(rows[0] == std::vector<std::string>{"part", "name", "category", "count", "screws", "ids"});
  for (const auto& r : rows) CHECK(r.size() == 6);
  CHECK(rows[1][1] == "Board, \"rev B\""); // quoted and read back whole
  CHECK(rows[2][3] == "2");
  CHECK(rows.back()[0] == (bom.lids > 0 ? "lid" : "enclosure"));
}

TEST_CASE("BOM screw sizes: M from the diameter, length in mm") {
  BomScrew s{3.0, 12.0, 4};
  CHECK(s.size() == "M3 x 12");
  s.diameter = 2.5;
  s.length = 6.36;
  CHECK(s.size() == "M2.5 x 6.4");
}
