// The bill of materials of a device: what to buy (its components, grouped where they are the same
// part, and the screws by size) and what to print (the enclosure and its lids). CSV for
// spreadsheets and shops: `mountwise bom DEVICE` and File > Export BOM in the app.
#pragma once

#include "core/model/device.h"

#include <string>
#include <vector>

namespace mw {

// Screws of one size: diameter from the fastener's radius, length as modelled.
struct BomScrew {
  double diameter = 0.0; // mm
  double length = 0.0;   // mm
  int count = 0;
  std::string size() const; // "M3 x 12"
};

struct BomLine {
  std::string part;             // the id without a copy suffix ("battery" for "battery_2")
  std::string name;             // library name, else the id
  std::string category;         // "board", "motor", ... ("" when the device has none)
  std::vector<std::string> ids; // every component of this line
  std::vector<BomScrew> screws; // the screws of all of them, by size
  int count() const { return int(ids.size()); }
};

struct BillOfMaterials {
  std::vector<BomLine> lines;   // device order of each line's first component
  std::vector<BomScrew> screws; // all screws by size, smallest first
  int lids = 0;                 // printed lids (the enclosure is one printed body)
};

// Components are one line when they are the same part: the same name and the same boxes and
// fasteners (their ids differ; a copy's pose does not matter).
BillOfMaterials billOfMaterials(const Device& device);

// "part,name,category,count,screws,ids", a line per part, a line per screw size ("screw"), and
// the printed bodies ("printed"); fields quoted where they need it (RFC 4180).
std::string bomCsv(const BillOfMaterials& bom);

} // namespace mw
