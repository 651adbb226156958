#pragma once
// Disc-state CSV: the format runs write and scenes read, so a prepared packing is reused exactly.
//   # dem2d disc state
//   # time_s = <t>            (comment lines: key = value metadata, e.g. walls' positions)
//   # sliding_work_total_J = <W>  (the run's total sliding work, Eq. 2; [discs_file] sliding_work = "keep")
//   id,x,y,theta,vx,vy,omega,radius,cluster,sliding_work,x_image
// Units: m, rad, m/s, rad/s, J; velocities at whole steps. Values are written with 17 significant
// digits, so a packing read back has exactly the positions, radii and whole-step velocities written.
#include <map>
#include <string>
#include <vector>

#include "core/disc_spec.hpp"

namespace dem2d {

struct DiscStateFile {
  std::map<std::string, std::string> meta;  // from "# key = value" lines
  std::vector<DiscSpec> discs;              // in id order
};

// Throws InputError naming the file, line and column.
DiscStateFile read_disc_state(const std::string& path);
// The file of `discs` (row k is disc id k), the run's total sliding work (Eq. 2) and the metadata lines.
std::string disc_state_csv(const std::vector<DiscSpec>& discs, double sliding_work_total_J, const std::map<std::string, std::string>& meta);

}  // namespace dem2d
