#pragma once
// Where dem2d finds the data files it reads at run time (reference_data/: the paper's Table 1, the
// Lees angularities, ...), in this order:
//   1. $DEM2D_DATA, when set: the folder that holds them;
//   2. beside the binary: <folder of the executable>/DEM2D_DATA_FROM_BIN, i.e. ../share/dem2d/reference_data
//      (the layout `cmake --install` makes; the build tree has the same layout, build/share/dem2d/reference_data
//      being a link to the source tree's reference_data).
// No path is compiled in: an installed binary does not read the source tree.
#include <string>

namespace dem2d {

// The folder, canonical (links resolved); throws std::runtime_error saying where it looked.
std::string reference_data_dir();
// The path of a file in it, canonical; throws std::runtime_error naming the file and where it looked.
std::string reference_data_file(const std::string& name);
// Where the folder is looked for, for messages: "$DEM2D_DATA = ..." or "beside the binary: ...".
std::string reference_data_origin();

}  // namespace dem2d
