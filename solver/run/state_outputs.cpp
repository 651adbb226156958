#include "run/state_outputs.hpp"

#include <map>

#include "snapshot/clusters_file.hpp"
#include "io/disc_state_csv.hpp"
#include "snapshot/disc_rows.hpp"
#include "io/json.hpp"
#include "observe/micromechanics.hpp"
#include "sim/contact_state.hpp"
#include "run/timeseries.hpp"

namespace dem2d {

namespace {
// the metadata lines of a state file: what a later scene reads back (walls' positions: point_from_discs_file)
std::map<std::string, std::string> state_meta(const Simulation& sim, const Scene& s) {
  std::map<std::string, std::string> m;
  m["scene"] = comment_text(s.file);
  m["step"] = std::to_string(sim.step_count());
  m["time_s"] = Json::number(sim.time());
  m["periodic_width_m"] = Json::number(s.settings.periodic_width);
  for (const Wall& w : sim.walls) {
    m["wall " + w.name + " x_m"] = Json::number(w.ox);
    m["wall " + w.name + " y_m"] = Json::number(w.oy);
  }
  return m;
}
}  // namespace

void write_state(RunFolder& folder, WriteMode mode, const Scene& s, const LayerReference& layer_ref, const Simulation& at,
                 const std::string& suffix) {
  auto put = [&](const std::string& name, const std::string& content) {
    mode == WriteMode::now ? folder.write(name, content) : folder.stage(name, content);
  };
  put("state_" + suffix + ".csv", disc_state_csv(disc_rows(at), at.ledger.sliding_work, state_meta(at, s)));
  if (!at.clusters.clusters.empty()) put("clusters_" + suffix + ".toml", clusters_toml(at));
  if (s.layers > 0) {
    const std::vector<MicroRow> micro = micromechanics(granular_sample(at), s.layers).bands;
    put("layers_" + suffix + ".csv", layer_profile_csv(layer_profile(at, layer_ref, s.layers), micro, at.time()));
  }
  // the contacts, bonds and contact history of the state ([discs_file] contacts_path reads it back)
  if (s.contacts_output) put("contacts_" + suffix + ".csv", contacts_csv(at));
}

}  // namespace dem2d
