// Derivation tables (seed 004 iii): static knowledge such as ISO metric screw sizes ->
// tightening torque, speed and timeout, each row with its source.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "tcc/model/units.h"
#include "tcc/support/source_loc.h"

namespace tcc::model {

struct TableColumn {
  std::string name;
  std::string unit;  // display unit as written
  Dimension dim;
};

struct TableRow {
  std::string key;                       // "M4"
  std::map<std::string, double> values;  // column -> SI value
  std::string source;                    // where the numbers come from
  SourceLoc loc;
};

struct Table {
  std::string name;
  SourceLoc loc;
  std::string description;
  std::string key;  // name of the key column ("size")
  std::vector<TableColumn> columns;
  std::vector<TableRow> rows;

  const TableRow* FindRow(std::string_view k) const;
  const TableColumn* FindColumn(std::string_view c) const;
};

}  // namespace tcc::model
