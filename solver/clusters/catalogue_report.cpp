#include "clusters/catalogue_report.hpp"

#include "clusters/angularity.hpp"
#include "clusters/caliper.hpp"
#include "clusters/catalogue.hpp"
#include "clusters/declustering.hpp"

#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace dem2d::clusters {
namespace {

struct CatalogueRow {
  const ClusterType* type;
  double mass_kg;
  double min_caliper_m;
  double lees_angularity;  // rounded-outline convention of clusters/angularity.hpp
};

std::vector<CatalogueRow> catalogue_rows(double density_kg_m3, double thickness_m) {
  std::vector<const ClusterType*> types{&single_disc_type()};
  for (const ClusterType& t : catalogue())
    types.push_back(&t);
  std::vector<CatalogueRow> rows;
  for (const ClusterType* t : types) {
    const std::vector<Eigen::Vector2d> centres = place(*t, 1.0, Eigen::Vector2d::Zero(), 0.0);
    rows.push_back({t, cluster_mass_kg(*t, 1.0, density_kg_m3, thickness_m),
                    min_caliper_width(centres, 0.5 * t->disc_diameter_m),
                    lees_angularity(*t, CornerConvention::rounded_hull).value});
  }
  return rows;
}

// One break event: the result, or the error the mode raised.
struct Outcome {
  std::optional<DeclusterResult> result;
  std::string error;
};

Outcome break_event(const ClusterType& type, int disc, DeclusterMode mode,
                    const DeclusteringTable& table) {
  try {
    return {decluster(intact_shape(type), {disc}, mode, table), ""};
  } catch (const std::exception& e) {
    return {std::nullopt, e.what()};
  }
}

std::string number_list(const std::vector<int>& discs) {
  std::string out;
  for (std::size_t k = 0; k < discs.size(); ++k)
    out += (k ? "," : "") + std::to_string(discs[k] + 1);
  return out;
}

std::string describe(const Outcome& o) {
  if (!o.result) return "ERROR " + o.error;
  std::string out;
  for (const Fragment& f : o.result->fragments)
    out += f.type_name + "[" + number_list(f.discs) + "] + ";
  return out + "free[" + number_list(o.result->free_discs) + "]";
}

std::string format(const char* fmt, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, value);
  return buffer;
}

std::string json_number(double value) {
  return format("%.17g", value);
}

std::string json_int_list(const std::vector<int>& discs) {
  return "[" + number_list(discs) + "]";
}

std::string json_event(const ClusterType& type, int disc, DeclusterMode mode, const Outcome& o) {
  std::string out = "{\"type\":" + json_quote(type.name) +
                    ",\"mode\":" + json_quote(to_string(mode)) +
                    ",\"broken_disc\":" + std::to_string(disc + 1);
  if (!o.result) return out + ",\"error\":" + json_quote(o.error) + "}";
  out += ",\"fragments\":[";
  for (std::size_t k = 0; k < o.result->fragments.size(); ++k) {
    const Fragment& f = o.result->fragments[k];
    out += std::string(k ? "," : "") + "{\"type\":" + json_quote(f.type_name) +
           ",\"discs\":" + json_int_list(f.discs) + "}";
  }
  return out + "],\"free_discs\":" + json_int_list(o.result->free_discs) + "}";
}

}  // namespace

std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string catalogue_text(const DeclusteringTable& table, double density_kg_m3,
                           double thickness_m) {
  std::ostringstream out;
  out << "Cluster catalogue (disc diameters: paper Table 2; geometry and numbering: "
         "docs/design.md section 3.1)\n"
      << "mass for density " << density_kg_m3 << " kg/m^3 and thickness " << thickness_m * 1e3
      << " mm, size scale 1; Lees A: Lees' degree of angularity, one view, corner tips on the "
         "rounded outline (solver/clusters/angularity.hpp)\n\n";
  out << "type    discs  disc d (mm)  mass (kg)     min caliper (mm)  Lees A\n";
  for (const CatalogueRow& r : catalogue_rows(density_kg_m3, thickness_m)) {
    char line[128];
    std::snprintf(line, sizeof line, "%-7s %5zu  %11.3f  %.6e  %16.4f  %6.1f\n", r.type->name.c_str(),
                  r.type->centres_d.size(), r.type->disc_diameter_m * 1e3, r.mass_kg,
                  r.min_caliper_m * 1e3, r.lees_angularity);
    out << line;
  }
  out << "\nBreak events (disc numbers are the broken type's local numbers, 1-based; table mode: "
      << table.source << ")\n";
  for (const ClusterType& type : catalogue())
    for (int disc = 0; disc < static_cast<int>(type.centres_d.size()); ++disc) {
      char head[32];
      std::snprintf(head, sizeof head, "%-4s break %d", type.name.c_str(), disc + 1);
      out << head << "  table: " << describe(break_event(type, disc, DeclusterMode::table, table))
          << "   rigidity: " << describe(break_event(type, disc, DeclusterMode::rigidity, table))
          << "\n";
    }
  return out.str();
}

std::string catalogue_json(const DeclusteringTable& table, double density_kg_m3,
                           double thickness_m) {
  std::string out = "{\"catalogue\":[";
  const std::vector<CatalogueRow> rows = catalogue_rows(density_kg_m3, thickness_m);
  for (std::size_t k = 0; k < rows.size(); ++k)
    out += std::string(k ? "," : "") + "{\"type\":" + json_quote(rows[k].type->name) +
           ",\"discs\":" + std::to_string(rows[k].type->centres_d.size()) +
           ",\"disc_diameter_m\":" + json_number(rows[k].type->disc_diameter_m) +
           ",\"mass_kg\":" + json_number(rows[k].mass_kg) +
           ",\"min_caliper_m\":" + json_number(rows[k].min_caliper_m) +
           ",\"lees_angularity\":" + json_number(rows[k].lees_angularity) + "}";
  out += "],\"break_events\":[";
  bool first = true;
  for (const ClusterType& type : catalogue())
    for (int disc = 0; disc < static_cast<int>(type.centres_d.size()); ++disc)
      for (DeclusterMode mode : {DeclusterMode::table, DeclusterMode::rigidity}) {
        out += std::string(first ? "" : ",") +
               json_event(type, disc, mode, break_event(type, disc, mode, table));
        first = false;
      }
  return out + "]}\n";
}

std::string catalogue_text(double density_kg_m3, double thickness_m) {
  return catalogue_text(load_table1(default_table1_path()), density_kg_m3, thickness_m);
}

std::string catalogue_json(double density_kg_m3, double thickness_m) {
  return catalogue_json(load_table1(default_table1_path()), density_kg_m3, thickness_m);
}

}  // namespace dem2d::clusters
