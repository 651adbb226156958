// Verification of clusters, damage and declustering (issue "Clusters, sliding-work damage and
// declustering"): Table 1, mass conservation through breakage, free clusters keep their shape,
// breakage at the predicted sliding distance, the energy-density scaling of Eq. 1, overstress.
#include <cmath>
#include <numeric>

#include "clusters/catalogue.hpp"
#include "clusters/declustering.hpp"
#include "clusters/reference_tables.hpp"
#include "harness/validation_case.hpp"
#include "scene/scene_checks.hpp"
#include "observe/breakage.hpp"
#include "observe/momentum.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d::validation {

namespace {

// 1. Every break event of Table 1, in both modes, from reference_data/table1_declustering.csv.
void table1(CaseContext& c) {
  c.kind = "paper";
  const clusters::DeclusteringTable table = clusters::load_table1(clusters::default_table1_path());
  for (const auto mode : {clusters::DeclusterMode::table, clusters::DeclusterMode::rigidity}) {
    int rows = 0, matching = 0;
    for (const clusters::Table1Row& row : table.rows) {
      ++rows;
      const clusters::ClusterShape shape = clusters::intact_shape(*clusters::find_cluster_type(row.type));
      const clusters::DeclusterResult r = clusters::decluster(shape, {row.breaking_disc - 1}, mode, table);
      std::map<std::string, int> counts;
      for (const auto& f : r.fragments) ++counts[f.type_name];
      bool same = static_cast<int>(r.free_discs.size()) == row.singles;
      for (const auto& [type, n] : row.fragments) same = same && counts[type] == n;
      int fragments = 0;
      for (const auto& kv : row.fragments) fragments += kv.second;
      same = same && static_cast<int>(r.fragments.size()) == fragments;
      matching += same;
    }
    c.absolute(clusters::to_string(mode) + ".rows_matching", "break events of Table 1 reproduced (" + clusters::to_string(mode) + " mode)",
               matching, rows, 0, "rows", "paper Table 1 (reference_data/table1_declustering.csv, 42 break events)", "exact: every row");
  }
}

Scene free_cluster_scene(const std::string& type, double x, double rim_speed, double* omega_out) {
  Scene s = load_validation_scene("clusters/scenes/free_cluster.toml");
  s.discs.clear();
  s.bonds.clear();
  s.clusters.clear();
  const clusters::ClusterType& ct = *clusters::find_cluster_type(type);
  const auto centres = clusters::place(ct, 1.0, Eigen::Vector2d(x, 1e-3), 0.3);
  const double r = 0.5 * ct.disc_diameter_m;
  double reach = 0;
  for (const auto& p : centres) reach = std::max(reach, (p - Eigen::Vector2d(x, 1e-3)).norm() + r);
  const double omega = rim_speed / reach;
  if (omega_out) *omega_out = omega;
  Scene::Cluster cl;
  cl.shape = clusters::intact_shape(ct);
  for (std::size_t k = 0; k < centres.size(); ++k) {
    DiscSpec d;
    d.radius = r;
    const double W = s.settings.periodic_width;
    const double image = std::floor(centres[k].x() / W);
    d.x = centres[k].x() - image * W;
    d.x_image = static_cast<int>(image);
    d.y = centres[k].y();
    d.vx = 0.5 - omega * (centres[k].y() - 1e-3);
    d.vy = 0.2 + omega * (centres[k].x() - x);
    d.omega = omega;
    d.cluster = 0;
    cl.discs.push_back(static_cast<int>(k));
    cl.shape.centres[k] = centres[k];
    cl.shape.radii[k] = r;
    s.discs.push_back(d);
  }
  for (const auto& b : ct.bonds) s.bonds.push_back({b.first, b.second});
  s.clusters.push_back(cl);
  s.damage = DamageSettings{};
  return s;
}

// 3. A free cluster translating and spinning keeps its shape; momentum is conserved.
void free_cluster(CaseContext& c) {
  for (const auto& ct : clusters::catalogue()) {
    const double x = ct.name == "C7A" ? 0.0 : 1.0e-3;  // C7A straddles the periodic seam
    double omega = 0;
    Scene s = free_cluster_scene(ct.name, x, 1.0, &omega);
    s.duration = 1e5 * s.settings.dt;
    derive_time_step(s, 0);
    Simulation sim = build_simulation(s);
    sim.observe();
    auto momenta = [&](double& px, double& py, double& L) {
      px = py = L = 0;
      const double W = s.settings.periodic_width;
      for (std::size_t i = 0; i < sim.discs.size(); ++i) {
        const double m = sim.discs.mass[i], vx = sim.vx_now(i), vy = sim.vy_now(i);
        const double xu = sim.discs.x[i] + sim.discs.x_image[i] * W;
        px += m * vx;
        py += m * vy;
        L += m * (xu * vy - sim.discs.y[i] * vx) + sim.omega_now(i) / sim.discs.inv_inertia[i];
      }
    };
    double px0, py0, L0, px1, py1, L1;
    momenta(px0, py0, L0);
    const Momentum lf0 = leapfrog_momentum(sim.discs, s.settings.periodic_width);
    double max_strain = 0;
    for (int k = 0; k < 100; ++k) {
      sim.advance(1000);
      for (std::size_t b = 0; b < sim.bonds.size(); ++b) {
        const std::size_t i = static_cast<std::size_t>(sim.bonds.i[b]), j = static_cast<std::size_t>(sim.bonds.j[b]);
        double dx = sim.discs.x[j] - sim.discs.x[i];
        dx -= s.settings.periodic_width * std::round(dx / s.settings.periodic_width);
        const double d = std::hypot(dx, sim.discs.y[j] - sim.discs.y[i]);
        max_strain = std::max(max_strain, std::fabs(d - sim.bonds.rest_length[b]) / sim.bonds.rest_length[b]);
      }
    }
    sim.observe();
    momenta(px1, py1, L1);
    const Momentum lf1 = leapfrog_momentum(sim.discs, s.settings.periodic_width);
    const double p0 = std::hypot(px0, py0);
    const std::string t = ct.name;
    c.bound(t + ".bond_strain", t + ": largest bond strain over 1e5 steps, rim speed 1 m/s", max_strain, 1e-3, true, "-",
            "a rigid body keeps its shape; the centripetal load m omega^2 r strains the bonds by ~1e-6",
            "issue 'clusters' case 3: below 1e-3");
    c.relative(t + ".linear_momentum", t + ": linear momentum after 1e5 steps", std::hypot(px1, py1), p0, 1e-12, "kg m/s",
               "internal bond forces are pairwise equal and opposite", "round-off: 1e-12");
    c.bound(t + ".angular_momentum", t + ": |L_end - L_0| / sum (|m x x v| + |I omega|) after 1e5 steps, L = sum m x_n x v_{n-1/2} + I omega_{n-1/2}",
            std::fabs(lf1.L - lf0.L) / lf0.L_scale, 1e-12, true, "-",
            "no external torque: the bond forces act through one shared contact point (contact/pair_kinematics.hpp), and the "
            "scheme conserves this L exactly (observe/momentum.hpp)",
            "round-off: 1e-12 (was 1e-4 of the whole-step L while the radius arms left a strain-size moment)");
  }
}

// 2. Mass is conserved when every disc of every cluster type breaks in the same step.
void mass_conservation(CaseContext& c) {
  Scene s = load_validation_scene("clusters/scenes/free_cluster.toml");
  s.discs.clear();
  s.bonds.clear();
  s.clusters.clear();
  s.settings.periodic_width = 0;
  double x = 0;
  for (const auto& ct : clusters::catalogue()) {
    Scene one = free_cluster_scene(ct.name, 1e-3, 1.0, nullptr);
    const int offset = static_cast<int>(s.discs.size());
    for (DiscSpec d : one.discs) {
      d.x += d.x_image * one.settings.periodic_width + x;
      d.x_image = 0;
      d.cluster = static_cast<int>(s.clusters.size());
      s.discs.push_back(d);
    }
    for (auto b : one.bonds) s.bonds.push_back({b[0] + offset, b[1] + offset});
    Scene::Cluster cl = one.clusters[0];
    for (int& d : cl.discs) d += offset;
    for (auto& p : cl.shape.centres) p.x() += x;
    s.clusters.push_back(cl);
    x += 1e-3;
  }
  // overstress with a limit no spinning cluster can stay under: every bond fails in the first step
  s.damage.overstress = true;
  s.damage.max_tension = 1e-12;
  s.damage.max_shear = 1e-12;
  s.damage.mode = clusters::DeclusterMode::table;
  s.duration = 200 * s.settings.dt;
  derive_time_step(s, 0);
  Simulation sim = build_simulation(s);
  const double m0 = std::accumulate(sim.discs.mass.begin(), sim.discs.mass.end(), 0.0);
  const std::size_t n0 = sim.discs.size();
  sim.advance(s.steps);
  const double m1 = std::accumulate(sim.discs.mass.begin(), sim.discs.mass.end(), 0.0);
  std::size_t free = 0;
  for (std::size_t i = 0; i < sim.discs.size(); ++i) free += sim.discs.cluster[i] < 0;
  const std::string src = "breakage only relinks discs (paper section II: no loss of mass or of fragments)";
  c.absolute("mass", "total disc mass after every cluster broke", m1, m0, 0, "kg", src, "exact");
  c.absolute("discs", "number of discs", static_cast<double>(sim.discs.size()), static_cast<double>(n0), 0, "-", src, "exact");
  c.absolute("free_discs", "free discs after every disc broke in one step", static_cast<double>(free), static_cast<double>(n0), 0, "-",
             "every bond overloaded: every disc breaks", "exact");
  c.absolute("clusters_left", "clusters left", static_cast<double>(sim.clusters.alive_count()), 0, 0, "-", "all broken", "exact");
  c.absolute("events", "breakage events recorded", static_cast<double>(sim.break_events.size()), static_cast<double>(n0), 0, "-",
             "one event per disc that left a cluster", "exact");
  c.absolute("bonds_left", "bonds left", static_cast<double>(sim.bonds.size()), 0, 0, "-", "all broken", "exact");
}

// The dragged-cluster scene: C3 apex down, every disc glued to the slider, apex on the floor at the
// static overlap N / kn; the slider starts moving after a settling phase. Returns the slider
// displacement when the first disc broke (and the time of the break).
struct DragBreak {
  double displacement = -1, threshold = 0, mu_N_over_kt = 0, N = 0, mu = 0;
  std::vector<std::vector<double>> rows;  // slider displacement, W of the apex disc, threshold
};

DragBreak drag_until_break(double size_scale, DiscVolume volume = DiscVolume::disc, double thickness = 0) {
  Scene s = load_validation_scene("clusters/scenes/dragged_cluster.toml");
  s.damage.volume = volume;
  if (thickness > 0) s.settings.thickness = thickness;
  const clusters::ClusterType& ct = *clusters::find_cluster_type("C3");
  const double N = -s.walls[1].load_fy, kn = linear_law(s.walls[0].law).kn;
  // place the cluster so that its lowest disc (3, apex down) overlaps the floor by N / kn
  s.discs.clear();
  s.bonds.clear();
  s.clusters.clear();
  const auto centres = clusters::place(ct, size_scale, Eigen::Vector2d(1e-3, 0.0), M_PI);
  const double r = 0.5 * ct.disc_diameter_m * size_scale;
  double ymin = 1e9, ymax = -1e9;
  for (const auto& p : centres) ymin = std::min(ymin, p.y()), ymax = std::max(ymax, p.y());
  const double lift = (r - N / kn) - ymin;
  Scene::Cluster cl;
  cl.shape = clusters::intact_shape(ct);
  for (std::size_t k = 0; k < centres.size(); ++k) {
    DiscSpec d;
    d.radius = r;
    d.x = centres[k].x();
    d.y = centres[k].y() + lift;
    d.cluster = 0;
    cl.discs.push_back(static_cast<int>(k));
    cl.shape.centres[k] = Eigen::Vector2d(d.x, d.y);
    cl.shape.radii[k] = r;
    s.discs.push_back(d);
  }
  for (const auto& b : ct.bonds) s.bonds.push_back({b.first, b.second});
  s.clusters.push_back(cl);
  s.walls[1].oy = ymax + lift + r;  // the slider touches the top discs at zero overlap
  derive_time_step(s, 0);
  Simulation sim = build_simulation(s);
  std::vector<std::int32_t> all = {0, 1, 2};
  sim.glue(1, all);
  sim.advance(2000);  // settle (nothing moves tangentially yet)
  const double v = 0.05;
  sim.walls[1].vx = v;
  const double x0 = sim.walls[1].dx_total;
  DragBreak out;
  out.N = N;
  out.mu = linear_law(s.walls[0].law).mu;
  out.mu_N_over_kt = out.mu * N / linear_law(s.walls[0].law).kt;
  // Eq. 1's W0 V_i, written out here as the reference: the disc pi r^2 t, or the sphere (4/3) pi r^3
  out.threshold = volume == DiscVolume::disc ? s.damage.W0 * M_PI * r * r * s.settings.thickness : s.damage.W0 * 4.0 / 3.0 * M_PI * r * r * r;
  for (long k = 0; k < 10 * s.steps && sim.break_events.empty(); ++k) {
    sim.step();
    if (k % 50 == 0) out.rows.push_back({sim.walls[1].dx_total - x0, sim.discs.sliding_work[static_cast<std::size_t>(sim.index_of_id()[2])], out.threshold});
  }
  if (!sim.break_events.empty()) out.displacement = sim.walls[1].dx_total - x0;
  return out;
}

// 4 and 5. Breakage at the predicted sliding distance, and the energy-density scaling with size.
void drag_break(CaseContext& c) {
  const DragBreak a = drag_until_break(1.0), b = drag_until_break(2.0);
  const double predicted = a.mu_N_over_kt + a.threshold / (a.mu * a.N);
  c.relative("first_break_distance", "slider displacement at the first break (C3 apex disc)", a.displacement, predicted, 1e-2, "m",
             "Eq. 1-3: the apex disc slides under N; it breaks when mu N s = W0 V_i, s = displacement - mu N / kt",
             "issue 'clusters' case 4: within 1 %");
  std::vector<std::vector<double>> rows = a.rows;
  for (auto r : b.rows) rows.push_back({r[0], r[1], r[2], 2.0});
  for (auto& r : rows) if (r.size() == 3) r.push_back(1.0);
  c.write_csv("drag_break.csv", "slider_displacement_m,apex_sliding_work_J,threshold_W0_V_J,size_scale", rows);
  c.figure("drag_break", "Sliding work of the apex disc of a dragged C3 until it breaks",
           "Sliding work W_3 of the disc a C3 slides on, against the slider displacement, for size scale 1 and 2, until the "
           "first break; the dashed lines are the thresholds W0 V_3 of Eq. 1 (four times higher for the disc twice as large).",
           "reports/figures/drag_break.gp");
  c.relative("size_scaling", "sliding distance to break, size scale 2 over size scale 1", (b.displacement - b.mu_N_over_kt) / (a.displacement - a.mu_N_over_kt),
             4.0, 1e-2, "-", "Eq. 1: W_max = W0 V_i, V_i proportional to r^2 (equal work rate mu N v)", "issue 'clusters' case 5: within 1 %");
  // [damage] volume = "sphere": V_i = (4/3) pi r^3, the other reading of Eq. 1 (docs/design.md)
  const DragBreak sa = drag_until_break(1.0, DiscVolume::sphere), sb = drag_until_break(2.0, DiscVolume::sphere);
  c.relative("first_break_distance_sphere", "slider displacement at the first break, Eq. 1 with the sphere volume", sa.displacement,
             sa.mu_N_over_kt + sa.threshold / (sa.mu * sa.N), 1e-2, "m", "Eq. 1-3 with V_i = (4/3) pi r^3: breaks when mu N s = W0 (4/3) pi r^3",
             "as first_break_distance: within 1 %");
  c.relative("size_scaling_sphere", "sliding distance to break, size scale 2 over 1, sphere volume",
             (sb.displacement - sb.mu_N_over_kt) / (sa.displacement - sa.mu_N_over_kt), 8.0, 1e-2, "-",
             "Eq. 1 with V_i = (4/3) pi r^3: proportional to r^3", "as size_scaling: within 1 %");
  // Eq. 1's V_i = pi r^2 t holds the thickness: a threshold that dropped it (or took 1 mm for it) passes every
  // case with 1 mm discs (issue 31), so one run has discs half as thick
  const DragBreak thin = drag_until_break(1.0, DiscVolume::disc, 0.5e-3);
  c.relative("first_break_distance_half_thickness", "slider displacement at the first break, discs 0.5 mm thick", thin.displacement,
             thin.mu_N_over_kt + thin.threshold / (thin.mu * thin.N), 1e-2, "m",
             "Eq. 1-3 with V_i = pi r^2 t, t = 0.5 mm: the apex disc breaks when mu N s = W0 pi r^2 t, s = displacement - mu N / kt",
             "issue 'clusters' case 4: within 1 %");
}

// 6. The overstress criterion breaks a C3 in tension at the force it was given.
void overstress(CaseContext& c) {
  Scene s = load_validation_scene("clusters/scenes/pulled_c3.toml");
  const double left = std::min({s.discs[0].x, s.discs[1].x, s.discs[2].x}), right = std::max({s.discs[0].x, s.discs[1].x, s.discs[2].x});
  const double r = s.discs[0].radius;
  s.walls[0].ox = left - r + 1e-9;
  s.walls[1].ox = right + r - 1e-9;
  Simulation sim = build_simulation(s);
  const double d50_initial = clusters::paper_d50(current_grains(sim));
  const double limit = s.damage.max_tension;
  double previous = 0;  // largest bond tension at the step before the break
  for (long k = 0; k < s.steps; ++k) {
    sim.step();
    if (!sim.break_events.empty()) break;
    previous = 0;
    for (std::size_t b = 0; b < sim.bonds.size(); ++b) previous = std::max(previous, -sim.bonds.fn[b]);
  }
  const bool broke = !sim.break_events.empty();
  double at_break = 0;
  for (const auto& e : sim.break_events) at_break = std::max(at_break, e.max_bond_tension);
  c.absolute("broke", "the pulled C3 broke", broke ? 1 : 0, 1, 0, "-", "tension grows until the criterion fires", "must break");
  c.bound("tension_at_break_above", "largest bond tension when it broke", at_break, limit, false, "N",
          "overstress criterion: breaks when a bond's tension exceeds max_bond_tension_N", "not before the limit");
  c.bound("tension_at_break_within_step", "largest bond tension at the break, above the limit by at most one step's increment", at_break - limit,
          at_break - previous, true, "N", "the criterion is checked every step", "issue 'clusters' case 6: within one step's load increment");
  c.info("step_increment", "bond tension increment over the break step", at_break - previous, "N", "");
  c.absolute("free_discs", "discs freed (C3 breaks into three singles, Table 1)", static_cast<double>(sim.break_events.size()), 3, 0, "-",
             "paper Table 1: C3 -> 3 singles", "exact");
  // The breakage factor B = D50i / D50f (Eq. 3-5) of a C3 broken into three singles of diameter d: its minimum
  // caliper width is d (1 + sqrt(3)/2) (the height of the triangle of centres plus one diameter), theirs d.
  const double d50_final = clusters::paper_d50(current_grains(sim));
  c.relative("breakage_factor", "breakage factor B = D50i / D50f of the C3 broken into three singles (Eq. 3-5)",
             clusters::breakage_factor(d50_initial, d50_final), 1.0 + std::sqrt(3.0) / 2.0, 1e-12, "-",
             "closed form: D50i = min caliper of the C3 = d (1 + sqrt(3)/2), D50f = d (three equal singles)", "round-off: 1e-12");
}

}  // namespace

DEM2D_VALIDATION_CASE("clusters.table1", "clusters", "Table 1 declustering, both modes", table1);
DEM2D_VALIDATION_CASE("clusters.mass_conservation", "clusters", "Mass conservation when every disc breaks in one step", mass_conservation);
DEM2D_VALIDATION_CASE("clusters.free_cluster", "clusters", "Free spinning clusters keep their shape and momentum", free_cluster);
DEM2D_VALIDATION_CASE("clusters.drag_break", "clusters", "Breakage at the predicted sliding distance; W0 V scaling", drag_break);
DEM2D_VALIDATION_CASE("clusters.overstress", "clusters", "Overstress criterion breaks a C3 at the given tension", overstress);

}  // namespace dem2d::validation
