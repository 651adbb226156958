#include "clusters/reference_tables.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "io/reference_data.hpp"

namespace dem2d::clusters {
namespace {

struct CsvLine {
  int number = 0;
  std::vector<std::string> fields;
};

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// Non-empty, non-comment lines split at commas.
std::vector<CsvLine> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  std::vector<CsvLine> lines;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    text = trim(text);
    if (text.empty() || text[0] == '#') continue;
    CsvLine line;
    line.number = number;
    std::stringstream ss(text);
    for (std::string field; std::getline(ss, field, ',');)
      line.fields.push_back(trim(field));
    if (!text.empty() && text.back() == ',') line.fields.emplace_back();
    lines.push_back(std::move(line));
  }
  if (lines.empty()) throw std::runtime_error(path + ": no header line");
  return lines;
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& why) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + why);
}

int parse_count(const std::string& path, int line, const std::string& field,
                const std::string& column) {
  std::size_t used = 0;
  int value = -1;
  try {
    value = std::stoi(field, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != field.size() || value < 0)
    fail(path, line, "column '" + column + "' must be a non-negative integer, got '" + field + "'");
  return value;
}

double parse_positive(const std::string& path, int line, const std::string& field,
                      const std::string& column) {
  std::size_t used = 0;
  double value = -1.0;
  try {
    value = std::stod(field, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != field.size() || !(value > 0.0))
    fail(path, line, "column '" + column + "' must be a positive number, got '" + field + "'");
  return value;
}

void expect_fields(const std::string& path, const CsvLine& line, std::size_t count) {
  if (line.fields.size() != count)
    fail(path, line.number,
         "expected " + std::to_string(count) + " fields, found " +
             std::to_string(line.fields.size()));
}

// A two-column table `type,<column>` of positive numbers, one row per type.
std::vector<std::pair<std::string, double>> read_type_values(const std::string& path,
                                                             const std::string& column) {
  const std::vector<CsvLine> lines = read_csv(path);
  const CsvLine& header = lines.front();
  if (header.fields != std::vector<std::string>{"type", column})
    fail(path, header.number, "header must be 'type," + column + "'");
  std::vector<std::pair<std::string, double>> rows;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    expect_fields(path, lines[k], 2);
    if (lines[k].fields[0].empty()) fail(path, lines[k].number, "empty type");
    rows.emplace_back(lines[k].fields[0],
                      parse_positive(path, lines[k].number, lines[k].fields[1], column));
  }
  return rows;
}

}  // namespace

const Table1Row* DeclusteringTable::find(const std::string& type, int breaking_disc) const {
  for (const Table1Row& row : rows)
    if (row.type == type && row.breaking_disc == breaking_disc) return &row;
  return nullptr;
}

bool DeclusteringTable::covers(const std::string& type) const {
  for (const Table1Row& row : rows)
    if (row.type == type) return true;
  return false;
}

DeclusteringTable load_table1(const std::string& path) {
  const std::vector<CsvLine> lines = read_csv(path);
  const CsvLine& header = lines.front();
  if (header.fields.size() < 3 || header.fields[0] != "type" ||
      header.fields[1] != "breaking_disc" || header.fields[2] != "singles")
    fail(path, header.number, "header must start with 'type,breaking_disc,singles'");
  DeclusteringTable table;
  table.source = path;
  table.fragment_types.assign(header.fields.begin() + 3, header.fields.end());
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const CsvLine& line = lines[k];
    expect_fields(path, line, header.fields.size());
    Table1Row row;
    row.type = line.fields[0];
    if (row.type.empty()) fail(path, line.number, "empty type");
    row.breaking_disc = parse_count(path, line.number, line.fields[1], "breaking_disc");
    if (row.breaking_disc < 1) fail(path, line.number, "breaking_disc must be >= 1");
    row.singles = parse_count(path, line.number, line.fields[2], "singles");
    for (std::size_t c = 3; c < line.fields.size(); ++c) {
      const int count = parse_count(path, line.number, line.fields[c], header.fields[c]);
      if (count > 0) row.fragments[header.fields[c]] = count;
    }
    if (table.find(row.type, row.breaking_disc))
      fail(path, line.number,
           "duplicate row for " + row.type + " disc " + std::to_string(row.breaking_disc));
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::vector<DiscDiameterRow> load_table2(const std::string& path) {
  std::vector<DiscDiameterRow> rows;
  for (const auto& [type, value] : read_type_values(path, "disc_diameter_m"))
    rows.push_back({type, value});
  return rows;
}

std::vector<AngularityRow> load_angularity_lees(const std::string& path) {
  std::vector<AngularityRow> rows;
  for (const auto& [type, value] : read_type_values(path, "lees_angularity"))
    rows.push_back({type, value});
  return rows;
}

std::string default_table1_path() { return reference_data_file("table1_declustering.csv"); }

std::string default_angularity_lees_path() { return reference_data_file("angularity_lees.csv"); }

}  // namespace dem2d::clusters
