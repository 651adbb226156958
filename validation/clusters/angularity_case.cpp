// Lees' degree of angularity of every cluster type (issue "Validation harness and reports", item 3)
// beside the paper's 513 (C3), 532 (C4), 702 (C5A) of Section IV.E, read from
// reference_data/angularity_lees.csv. The definition and our corner conventions are stated in
// solver/clusters/angularity.hpp; the paper's ref. [3], where its values were computed, is not
// available, so the comparison rows say "reproduced" or "differs" (harness/verdict.hpp).
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

#include "clusters/angularity.hpp"
#include "clusters/catalogue.hpp"
#include "clusters/reference_tables.hpp"
#include "harness/validation_case.hpp"
#include "harness/verdict.hpp"
#include "io/text_file.hpp"

namespace dem2d::validation {

namespace {

using clusters::CornerConvention;

const char* const definition =
    "A = sum over convex corners of (180 - alpha) x / r (Lees 1964), one view; corners: the discs at the vertices "
    "of the convex hull of the centres, alpha the angle between the tangent segments meeting there";

std::string fixed(double value, const char* fmt = "%.1f") {
  char b[32];
  std::snprintf(b, sizeof b, fmt, value);
  return b;
}

// "C4: 4 corners, r = 0.933 d" for the notes.
std::string describe(const std::string& type, const clusters::ClusterAngularity& a) {
  return type + ": " + std::to_string(a.corners.size()) + " corners, r = " + fixed(a.circle.radius, "%.3f") + " d";
}

void angularity(CaseContext& c) {
  c.kind = "paper";
  const std::string reference_file = clusters::default_angularity_lees_path();
  std::map<std::string, double> paper;
  for (const auto& row : clusters::load_angularity_lees(reference_file)) paper[row.type] = row.lees_angularity;

  std::map<std::string, clusters::ClusterAngularity> rounded, tangent;
  std::string table = "# type,index,rounded_hull,tangent_polygon,paper\n";
  int index = 0;
  for (const clusters::ClusterType& t : clusters::catalogue()) {
    rounded[t.name] = clusters::lees_angularity(t, CornerConvention::rounded_hull);
    tangent[t.name] = clusters::lees_angularity(t, CornerConvention::tangent_polygon);
    c.info(t.name + ".rounded_hull", t.name + ": Lees angularity, tips on the rounded outline (our convention)",
           rounded[t.name].value, "-", std::string(definition) + "; tip on the corner disc's arc. " + describe(t.name, rounded[t.name]));
    c.info(t.name + ".tangent_polygon", t.name + ": Lees angularity, tips where the tangent lines meet (second convention)",
           tangent[t.name].value, "-", std::string(definition) + "; tip at the apex of the tangent lines.");
    const auto p = paper.find(t.name);
    table += t.name + "," + std::to_string(index++) + "," + fixed(rounded[t.name].value, "%.3f") + "," +
             fixed(tangent[t.name].value, "%.3f") + "," + (p == paper.end() ? "nan" : fixed(p->second)) + "\n";
  }

  const std::string rs_file = "paper Section IV.E (text on Figure 9), citing its ref. [3] (reference_data/angularity_lees.csv)";
  for (const auto& [type, value] : paper) {
    if (!rounded.count(type)) throw std::runtime_error(reference_file + ": type " + type + " is not in the catalogue");
    Check& k = c.relative(type + ".vs_paper", type + ": our Lees angularity (rounded outline) vs the paper's", rounded[type].value, value, 0.01, "-",
                          rs_file,
                          "the paper gives no uncertainty; 1 %: reproducing the paper's number (3 digits, 0.1 % rounding), "
                          "which only the convention of ref. [3] would do; outside it the row says 'differs'");
    k.notes = "ref. [3], where the paper's value was computed, is not available, so its corner convention is unknown; ours is stated in "
              "solver/clusters/angularity.hpp. With the tips at the tangent lines' apexes instead: " + fixed(tangent[type].value) + ".";
    k.verdict = verdict::of_claim(k.pass);
  }

  // The paper's claim that matters: C3 < C4 < C5A (Figure 9: the most angular type breaks most).
  const std::string rs_order = "paper Section IV.E: angularities 513 < 532 < 702 for C3, C4, C5A; 'C5A is the most angular of the three'";
  const std::string why =
      " " + describe("C3", rounded["C3"]) + ", " + describe("C4", rounded["C4"]) + ", " + describe("C5A", rounded["C5A"]) +
      ". A corner of 120 degrees adds only (180 - 120) x / r, and the larger inscribed circle divides every term. Tangent-apex tips give "
      "C3 " + fixed(tangent["C3"].value) + ", C4 " + fixed(tangent["C4"].value) + ", C5A " + fixed(tangent["C5A"].value) + ".";
  // a claim of the paper: reproduced where our convention gives it, else "differs" (harness/verdict.hpp)
  Check& c4c3 = c.bound("order.C4_minus_C3", "A(C4) - A(C3) (rounded outline): the paper has C4 more angular than C3",
                        rounded["C4"].value - rounded["C3"].value, 0.0, false, "-", rs_order, "the order only: at least 0");
  c4c3.notes = "the paper's C4 - C3 is 532 - 513 = 19, 4 % of either value." + why;
  c4c3.verdict = verdict::of_claim(c4c3.pass);
  Check& c5c4 = c.bound("order.C5A_minus_C4", "A(C5A) - A(C4) (rounded outline): the paper has C5A more angular than C4",
                        rounded["C5A"].value - rounded["C4"].value, 0.0, false, "-", rs_order, "the order only: at least 0");
  c5c4.notes = "the paper's C5A - C4 is 702 - 532 = 170." + why;
  c5c4.verdict = verdict::of_claim(c5c4.pass);
  c.info("order.C4_minus_C3.tangent_polygon", "A(C4) - A(C3) with tangent-apex tips (second convention)", tangent["C4"].value - tangent["C3"].value, "-", "");
  c.info("order.C5A_minus_C4.tangent_polygon", "A(C5A) - A(C4) with tangent-apex tips (second convention)", tangent["C5A"].value - tangent["C4"].value, "-", "");

  write_file_atomic(c.data_dir() + "/angularity.csv", table);
  c.figure("lees", "Lees' degree of angularity of every cluster type",
           "Lees' degree of angularity (one view) of each catalogue type under our two corner conventions (tips on the rounded outline; "
           "tips at the apex of the tangent lines), beside the values the paper gives for C3, C4 and C5A (Section IV.E, from its ref. [3], "
           "whose convention is unknown). The paper's claim is the order C3 < C4 < C5A.",
           "reports/figures/angularity.gp");
}

}  // namespace

DEM2D_VALIDATION_CASE("clusters.angularity", "clusters", "Lees' degree of angularity of the cluster types vs the paper's", angularity);

}  // namespace dem2d::validation
