// Micromechanics, verification 2 (issue 30, item 5): a triangular lattice of equal discs under a
// uniaxial strain gives the elastic stress of its closed form.
//
// The reading used: discs of diameter d on a triangular lattice, a linear normal spring kn between
// neighbours and no tangential stiffness at work (the lattice is strained affinely, so no contact
// slides or turns: the tangential springs stay unloaded whatever kt is). Such a central-force network
// is isotropic with the 2D Lame constants lambda = mu = sqrt(3) kn / 4 (per unit thickness), i.e.
// E = 2 kn / sqrt(3), nu = 1/3 (e.g. Ostoja-Starzewski 2002, Appl. Mech. Rev. 55(1):35, the
// triangular spring network). Compressed by eps along x with no strain along y (the uniaxial strain
// of an oedometer turned on its side), compression positive:
//   sigma_xx = (lambda + 2 mu) eps / t = 3 sqrt(3) kn eps / (4 t),   sigma_yy = lambda eps / t = sqrt(3) kn eps / (4 t)
// to first order in eps. The lattice is periodic in x (the strain is a shorter period); in y two
// flat walls hold it, each pressing its row with the force the diagonal contacts need, so every disc
// is exactly in equilibrium. Measured: the coarse-grained contact stress (observe/coarse_grained_fields.hpp,
// Gaussian and Lucy of width 2 d, one cell across the width) in the interior, a cutoff away from
// the end rows; and the whole sample's sigma_yy (the time series' column)
// against the walls' force. (The cells are one row spacing high: see below.) References: (i) the lattice's own cell average, sum over the three
// contacts of one disc of F (x) l over the area of one disc's cell (an independent sum: round-off),
// (ii) the linear closed form (tolerance: the lattice's geometric nonlinearity, of order eps).
#include <cmath>

#include "harness/validation_case.hpp"
#include "observe/coarse_grained_fields.hpp"
#include "observe/micromechanics.hpp"
#include "scene/scene_checks.hpp"
#include "sim/build_simulation.hpp"

namespace dem2d::validation {

namespace {

void lattice_elastic(CaseContext& c) {
  Scene s = load_validation_scene("micromechanics/scenes/flat_walls_box.toml");
  const double d = 3e-4, r = d / 2, eps = 1e-4, t = s.settings.thickness;
  const double kn = std::get<LinearSpringLaw>(s.settings.disc_law).kn;
  const int columns = 12, rows = 40;
  const double a = d * (1 - eps), h = d * std::sqrt(3.0) / 2;  // horizontal spacing (strained), row spacing
  const double diagonal = std::hypot(a / 2, h);
  const double fh = kn * (d - a), fd = kn * (d - diagonal);     // the horizontal and the diagonal contact's force
  const double wall_force = 2 * fd * h / diagonal;              // what a wall holds per disc of its row
  const double delta_wall = wall_force / kn;                    // the wall's kn is the material's
  s.settings.periodic_width = columns * a;
  s.discs.clear();
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      DiscSpec disc;
      disc.radius = r;
      disc.x = (i + 0.25 + 0.5 * (j % 2)) * a;
      disc.y = r - delta_wall + j * h;
      s.discs.push_back(disc);
    }
  s.walls[0].oy = 0;
  s.walls[1].oy = r - delta_wall + (rows - 1) * h + r - delta_wall;
  derive_time_step(s, 0);
  Simulation sim = build_simulation(s);
  sim.advance(50);
  sim.observe();
  const GranularSample sample = granular_sample(sim);
  // (i) one disc's cell: its horizontal contact and its two upward diagonals, over the cell's area a h
  const double cell = a * h * t;
  const double exact_xx = (fh * a + 2 * fd * (a / 2) * (a / 2) / diagonal) / cell;
  const double exact_yy = 2 * fd * h * h / diagonal / cell;
  // (ii) the closed form
  const double lame = std::sqrt(3.0) * kn / 4;
  const double closed_xx = 3 * lame * eps / t, closed_yy = lame * eps / t;
  // The coarse-grained stress averaged over a cell one row spacing high is the lattice's mean
  // exactly, for any kernel of unit integral (a convolution keeps the mean of a periodic field), as
  // long as the kernel of the cell stays where the lattice is periodic (between the first and the
  // last row): both kernels, one cell across the width, cells of height h.
  double worst_xx = 0, worst_yy = 0, worst_shear = 0, mean_xx = 0, mean_yy = 0;
  int interior = 0;
  for (const CgKernel::Type type : {CgKernel::gauss, CgKernel::lucy}) {
    CgKernel k;
    k.type = type;
    k.width = 2 * d;
    CgGrid grid = cg_grid(sample, 1, rows, k);
    grid.y0 = r - delta_wall + 0.3 * h;  // any offset: the cell's average does not depend on it
    grid.dy = h;
    const CgFields f = coarse_grain(sample, grid, k);
    const double first_row = r - delta_wall, last_row = first_row + (rows - 1) * h;
    for (int j = 0; j < grid.ny; ++j) {
      const double lo = grid.y0 + j * h;
      if (lo - k.cutoff() < first_row + 0.5 * h || lo + h + k.cutoff() > last_row - 0.5 * h) continue;
      const std::size_t q = static_cast<std::size_t>(j);
      ++interior;
      mean_xx += f.contact_xx[q];
      mean_yy += f.contact_yy[q];
      worst_xx = std::max(worst_xx, std::fabs(f.contact_xx[q] / exact_xx - 1));
      worst_yy = std::max(worst_yy, std::fabs(f.contact_yy[q] / exact_yy - 1));
      worst_shear = std::max({worst_shear, std::fabs(f.contact_xy[q] / exact_yy), std::fabs(f.contact_yx[q] / exact_yy)});
    }
  }
  mean_xx /= interior;
  mean_yy /= interior;
  const std::string lattice = "the lattice's cell average: sum of F (x) l over one disc's three contacts / (a h t), an independent sum";
  const std::string kernel_tol = "round-off: the kernels integrate to 1 exactly over the grid, and the line integrals are exact between the kinks of the cell weights";
  c.bound("interior_cells", "lattice: coarse-grained cells (Gaussian and Lucy) whose kernel reaches neither end row", interior, 10, false, "-",
          "the comparison needs an interior", "at least 10 cells (width 2 d, cells one row spacing high)");
  c.absolute("cg_xx_vs_lattice", "lattice: coarse-grained sigma_xx vs the lattice's cell average (worst interior cell, relative)", worst_xx, 0.0, 1e-9, "-",
             lattice, kernel_tol);
  c.absolute("cg_yy_vs_lattice", "lattice: coarse-grained sigma_yy vs the lattice's cell average (worst interior cell, relative)", worst_yy, 0.0, 1e-9, "-",
             lattice, kernel_tol);
  c.absolute("cg_shear", "lattice: coarse-grained sigma_xy, sigma_yx / sigma_yy (worst interior cell)", worst_shear, 0.0, 1e-9, "-",
             "a symmetric lattice under normal strain carries no shear", "round-off");
  const std::string closed = "closed form of the triangular central-force lattice, lambda = mu = sqrt(3) kn / 4: E = 2 kn / sqrt(3), nu = 1/3";
  const std::string nonlinear = "first order in eps: the lattice's geometric nonlinearity is of relative order eps = 1e-4; 5 eps";
  c.relative("sigma_xx_closed_form", "lattice: interior sigma_xx vs (lambda + 2 mu) eps / t", mean_xx, closed_xx, 5 * eps, "Pa", closed, nonlinear);
  c.relative("sigma_yy_closed_form", "lattice: interior sigma_yy vs lambda eps / t", mean_yy, closed_yy, 5 * eps, "Pa", closed, nonlinear);
  c.relative("ratio_closed_form", "lattice: sigma_yy / sigma_xx vs lambda / (lambda + 2 mu) = nu = 1/3 (2D uniaxial strain)", mean_yy / mean_xx, 1.0 / 3.0,
             5 * eps, "-", closed, nonlinear);
  const Micromechanics m = micromechanics(sample, 0);
  c.relative("sample_yy_vs_walls", "lattice: the whole sample's sigma_yy vs the lid's force / (W t)", m.sample.stress.total().yy,
             sim.walls[1].fy / (s.settings.periodic_width * t), 1e-10, "Pa", "static equilibrium: the boundary traction average",
             "round-off of overlaps ~1e-8 m as differences of positions ~1e-2 m: 1e-10");
  c.relative("sample_yy_closed_form", "lattice: the whole sample's sigma_yy vs lambda eps / t", m.sample.stress.total().yy, closed_yy, 5 * eps, "Pa", closed,
             nonlinear);
}

}  // namespace

DEM2D_VALIDATION_CASE("micromechanics.lattice_elastic", "micromechanics", "Triangular lattice under uniaxial strain: the elastic stress of its closed form",
                      lattice_elastic);

}  // namespace dem2d::validation
