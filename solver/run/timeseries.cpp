#include "run/timeseries.hpp"

#include <cstdio>
#include <stdexcept>

namespace dem2d {

std::string header_line(const Columns& columns) {
  std::string h;
  for (const ColumnGroup& g : columns)
    for (const std::string& n : g.names) h += (h.empty() ? "" : ",") + n;
  return h + "\n";
}

std::string row_line(const Columns& columns) {
  std::string row;
  std::vector<std::string> values;
  for (const ColumnGroup& g : columns) {
    values.clear();
    g.values(values);
    if (values.size() != g.names.size())
      throw std::logic_error("time series: a column group gave " + std::to_string(values.size()) + " values for " +
                             std::to_string(g.names.size()) + " columns (" + g.names.front() + ", ...)");
    for (const std::string& v : values) row += (row.empty() ? "" : ",") + v;
  }
  return row + "\n";
}

std::string g12(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", v);
  return b;
}

std::string e6(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6e", v);
  return b;
}

std::string count(long long v) { return std::to_string(v); }

std::string comment_text(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return text;
}

}  // namespace dem2d
