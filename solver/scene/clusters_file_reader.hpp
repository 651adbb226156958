#pragma once
// Reads a clusters file (format: snapshot/clusters_file.hpp) for the discs of a [discs_file]: adds its
// clusters to scene.clusters and its bonds (with their rest lengths) to scene.bonds. `first_disc`
// is the scene index of the state file's disc id 0; `file_discs` how many discs the state file has.
// Throws InputError naming the file, line and key.
#include <string>

#include "scene/scene.hpp"

namespace dem2d {

void read_clusters_file(const std::string& path, int first_disc, int file_discs, Scene& scene);

}  // namespace dem2d
