#pragma once
// The time series' schema: column groups, each declared by the observer that measures it with its
// names and the function that gives its values, so that the header and every row come from one list.
#include <functional>
#include <string>
#include <vector>

namespace dem2d {

struct ColumnGroup {
  std::vector<std::string> names;
  // appends one formatted value per name, for the current observation
  std::function<void(std::vector<std::string>& values)> values;
};

using Columns = std::vector<ColumnGroup>;

std::string header_line(const Columns& columns);  // "step,time_s,...\n"
// One row; throws std::logic_error when a group gives another number of values than it has names.
std::string row_line(const Columns& columns);

// The formats of the values: %.12g, %.6e, an integer.
std::string g12(double v);
std::string e6(double v);
std::string count(long long v);

// Text for a "# ..." comment line: control characters (a newline in a path) become '?'.
std::string comment_text(std::string text);

}  // namespace dem2d
