#pragma once
// Text and JSON for the command `dem2d clusters`: the catalogue and, for every type and every disc
// k, what remains when k breaks off, in table mode and in rigidity mode (to read beside Table 1).
#include "clusters/reference_tables.hpp"

#include <string>

namespace dem2d::clusters {

inline constexpr double default_report_density_kg_m3 = 2650.0;  // quartz, docs/design.md section 5 item 4
inline constexpr double default_report_thickness_m = 1e-3;      // paper: 1 mm

// Table 1 read from default_table1_path(); grains at size scale 1 (the diameters of Table 2).
std::string catalogue_text(double density_kg_m3 = default_report_density_kg_m3,
                           double thickness_m = default_report_thickness_m);
std::string catalogue_json(double density_kg_m3 = default_report_density_kg_m3,
                           double thickness_m = default_report_thickness_m);

std::string catalogue_text(const DeclusteringTable& table, double density_kg_m3,
                           double thickness_m);
// {"catalogue":[{"type","discs","disc_diameter_m","mass_kg","min_caliper_m","lees_angularity"}],
//  "break_events":[{"type","mode","broken_disc","fragments":[{"type","discs"}],"free_discs"}]}
// disc numbers are 1-based local numbers of the broken type; an event that fails carries "error".
std::string catalogue_json(const DeclusteringTable& table, double density_kg_m3,
                           double thickness_m);

// s as a JSON string literal (quotes, backslash and control characters escaped).
std::string json_quote(const std::string& s);

}  // namespace dem2d::clusters
