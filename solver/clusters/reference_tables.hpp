#pragma once
// Loaders for the paper's tables kept as data in reference_data/ (see reference_data/README.md).
#include <map>
#include <string>
#include <vector>

namespace dem2d::clusters {

// One row of Table 1 of Jensen et al. (2001): what remains when one disc of a type breaks off.
struct Table1Row {
  std::string type;
  int breaking_disc = 0;                 // 1-based local number
  int singles = 0;                       // free discs, the breaking one included
  std::map<std::string, int> fragments;  // fragment type -> count (zero counts omitted)
};

struct DeclusteringTable {
  std::string source;                       // file it was read from
  std::vector<std::string> fragment_types;  // the "Declustering Scheme" columns after "singles"
  std::vector<Table1Row> rows;

  // The row for (type, 1-based breaking disc); nullptr when the table has none.
  const Table1Row* find(const std::string& type, int breaking_disc) const;
  // True when the table has at least one row for this type.
  bool covers(const std::string& type) const;
};

struct DiscDiameterRow {
  std::string type;
  double disc_diameter_m = 0.0;
};

// Lees' degree of angularity of a cluster type as the paper states it (Section IV.E, its ref. [3]).
struct AngularityRow {
  std::string type;
  double lees_angularity = 0.0;
};

// reference_data/table1_declustering.csv: header `type,breaking_disc,singles,<fragment types...>`,
// lines starting with '#' are comments. Throws std::runtime_error naming the file and line.
DeclusteringTable load_table1(const std::string& path);

// reference_data/table2_disc_diameters.csv: header `type,disc_diameter_m`.
std::vector<DiscDiameterRow> load_table2(const std::string& path);

// reference_data/angularity_lees.csv: header `type,lees_angularity`.
std::vector<AngularityRow> load_angularity_lees(const std::string& path);

// Their paths in the reference data folder (io/reference_data.hpp: $DEM2D_DATA or beside the binary);
// std::runtime_error when not found.
std::string default_table1_path();
std::string default_angularity_lees_path();

}  // namespace dem2d::clusters
