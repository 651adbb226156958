#include "contact/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dem2d {

void NeighbourList::configure(double periodic_width, double skin, bool sort_discs) {
  width_ = periodic_width;
  skin_ = skin;
  sort_ = sort_discs;
}

void NeighbourList::restore(std::vector<std::int32_t> start, std::vector<std::int32_t> partner,
                            std::vector<double> xi, std::int64_t rebuilds) {
  rebuilds_ = rebuilds;
  old_start_.clear();
  old_partner_.clear();
  old_xi_.clear();
  start_ = std::move(start);
  partner_ = std::move(partner);
  xi_ = std::move(xi);
}

namespace {
template <class T>
void permute(std::vector<T>& v, const std::vector<std::int32_t>& order, std::vector<T>& scratch) {
  scratch.resize(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = v[static_cast<std::size_t>(order[k])];
  v.swap(scratch);
}
}  // namespace

bool NeighbourList::rebuild(Discs& d, const BondedPairs& bonded) {
  ++rebuilds_;
  const std::size_t n = d.size();
  // Grid: cells at least one cut-off (largest pair distance + skin) wide.
  double rmax = 0, ymin = 1e300, ymax = -1e300, xmin = 1e300, xmax = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    rmax = std::max(rmax, d.radius[i]);
    ymin = std::min(ymin, d.y[i]);
    ymax = std::max(ymax, d.y[i]);
    xmin = std::min(xmin, d.x[i]);
    xmax = std::max(xmax, d.x[i]);
  }
  if (n == 0) {
    start_.assign(1, 0);
    partner_.clear();
    xi_.clear();
    order_.clear();
    inverse_.clear();
    return false;
  }
  cell_ = 2.0 * rmax + skin_;
  // Keep the grid proportional to N even if a disc has flown far away.
  const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
  const double span_y = ymax - ymin + cell_;
  const double span_x = width_ > 0 ? width_ : xmax - xmin + cell_;
  while ((span_x / cell_) * (span_y / cell_) > max_cells) cell_ *= 2.0;
  y0_ = ymin;
  x0_ = width_ > 0 ? 0.0 : xmin;
  ncy_ = static_cast<int>(span_y / cell_) + 1;
  if (width_ > 0) {
    ncx_ = static_cast<int>(std::floor(width_ / cell_));
    if (ncx_ < 3) ncx_ = 1;  // a single column: the x stencil would visit one cell twice
  } else {
    ncx_ = static_cast<int>(span_x / cell_) + 1;
  }
  const double inv_cx = width_ > 0 ? ncx_ / width_ : 1.0 / cell_;
  const double inv_cy = 1.0 / cell_;

  cell_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    int cx = static_cast<int>((d.x[i] - x0_) * inv_cx);
    int cy = static_cast<int>((d.y[i] - y0_) * inv_cy);
    cx = std::clamp(cx, 0, ncx_ - 1);
    cy = std::clamp(cy, 0, ncy_ - 1);
    cell_of_[i] = cell_id(cx, cy);
  }
  const std::size_t ncell = static_cast<std::size_t>(ncx_) * static_cast<std::size_t>(ncy_);
  counts_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++counts_[static_cast<std::size_t>(cell_of_[i]) + 1];
  for (std::size_t c = 0; c < ncell; ++c) counts_[c + 1] += counts_[c];
  cell_start_ = counts_;  // cell c holds sorted positions [cell_start_[c], cell_start_[c+1])
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    order_[static_cast<std::size_t>(counts_[static_cast<std::size_t>(cell_of_[i])]++)] =
        static_cast<std::int32_t>(i);
  inverse_.resize(n);
  for (std::size_t k = 0; k < n; ++k) inverse_[static_cast<std::size_t>(order_[k])] = static_cast<std::int32_t>(k);

  old_start_.swap(start_);
  old_partner_.swap(partner_);
  old_xi_.swap(xi_);

  bool resorted = false;
  if (sort_) {
    sort_by_cell(d);
    resorted = true;
  }
  build_pairs(d, bonded);
  carry_history(resorted);
  return resorted;
}

int NeighbourList::cell_id(int cx, int cy) const {
  const int strip = cx / kStripCells, x0 = strip * kStripCells;
  const int strip_width = std::min(kStripCells, ncx_ - x0);
  return x0 * ncy_ + cy * strip_width + (cx - x0);
}

void NeighbourList::cell_coords(int id, int& cx, int& cy) const {
  const int strip = id / (kStripCells * ncy_), x0 = strip * kStripCells;
  const int strip_width = std::min(kStripCells, ncx_ - x0);
  const int rest = id - x0 * ncy_;
  cy = rest / strip_width;
  cx = x0 + rest % strip_width;
}

void NeighbourList::sort_by_cell(Discs& d) {
  d.for_each_field([this](auto& field, auto) { permute(field, order_, scratch_for(field)); });
  permute(cell_of_, order_, scratch_i_);
}

void NeighbourList::build_pairs(const Discs& d, const BondedPairs& bonded) {
  const std::size_t n = d.size();
  start_.resize(n + 1);
  partner_.clear();
  const double w = width_, half_w = 0.5 * width_;
  const bool periodic = width_ > 0;
  // With sorting, cell_of_ is in the new order and discs of one cell are contiguous; without it,
  // walk the cells through order_.
  auto disc_at = [&](std::int32_t pos) { return sort_ ? pos : order_[static_cast<std::size_t>(pos)]; };
  // Half stencil: same cell (later discs only), then E, NW, N, NE.
  static const int sdx[4] = {1, -1, 0, 1};
  static const int sdy[4] = {0, 1, 1, 1};
  for (std::size_t i = 0; i < n; ++i) {
    start_[i] = static_cast<std::int32_t>(partner_.size());
    const int c = cell_of_[i];
    int cx, cy;
    cell_coords(c, cx, cy);
    const double xi = d.x[i], yi = d.y[i], ri = d.radius[i] + skin_;
    const std::int32_t idi = d.id[i];
    const bool may_bond = bonded.any();
    auto consider = [&](std::int32_t j) {
      double dx = d.x[static_cast<std::size_t>(j)] - xi;
      if (periodic) {
        if (dx > half_w) dx -= w;
        else if (dx < -half_w) dx += w;
      }
      const double dy = d.y[static_cast<std::size_t>(j)] - yi;
      const double cut = ri + d.radius[static_cast<std::size_t>(j)];
      if (dx * dx + dy * dy >= cut * cut) return;
      if (may_bond && bonded.bonded(idi, d.id[static_cast<std::size_t>(j)])) return;  // held by its bond
      partner_.push_back(j);
    };
    // same cell: discs after i in cell order
    {
      const std::int32_t b = cell_start_[static_cast<std::size_t>(c)], e = cell_start_[static_cast<std::size_t>(c) + 1];
      if (sort_) {
        for (std::int32_t p = static_cast<std::int32_t>(i) + 1; p < e; ++p) consider(p);
      } else {
        for (std::int32_t p = b; p < e; ++p) {
          const std::int32_t j = disc_at(p);
          if (j > static_cast<std::int32_t>(i)) consider(j);
        }
      }
    }
    const int nstencil = ncx_ == 1 ? 0 : 4;
    for (int s = -1; s < nstencil; ++s) {
      int nx, ny;
      if (s < 0) {  // with a single column only the cell above remains
        if (ncx_ != 1) continue;
        nx = cx;
        ny = cy + 1;
      } else {
        nx = cx + sdx[s];
        ny = cy + sdy[s];
      }
      if (ny < 0 || ny >= ncy_) continue;
      if (nx < 0 || nx >= ncx_) {
        if (!periodic) continue;
        nx = (nx + ncx_) % ncx_;
      }
      const std::size_t nc = static_cast<std::size_t>(cell_id(nx, ny));
      for (std::int32_t p = cell_start_[nc]; p < cell_start_[nc + 1]; ++p) consider(disc_at(p));
    }
  }
  start_[n] = static_cast<std::int32_t>(partner_.size());
  xi_.assign(partner_.size(), 0.0);
}

void NeighbourList::carry_history(bool resorted) {
  lost_pairs_ = 0;
  if (old_start_.empty()) return;
  const std::size_t n_old = old_start_.size() - 1;
  auto find_entry = [&](std::int32_t a, std::int32_t b) -> std::int32_t {
    for (std::int32_t k = start_[static_cast<std::size_t>(a)]; k < start_[static_cast<std::size_t>(a) + 1]; ++k)
      if (partner_[static_cast<std::size_t>(k)] == b) return k;
    return -1;
  };
  for (std::size_t a_old = 0; a_old < n_old; ++a_old) {
    for (std::int32_t k = old_start_[a_old]; k < old_start_[a_old + 1]; ++k) {
      const double h = old_xi_[static_cast<std::size_t>(k)];
      if (h == 0.0) continue;
      std::int32_t a = static_cast<std::int32_t>(a_old), b = old_partner_[static_cast<std::size_t>(k)];
      if (resorted) {
        a = inverse_[static_cast<std::size_t>(a)];
        b = inverse_[static_cast<std::size_t>(b)];
      }
      std::int32_t e = find_entry(a, b);
      if (e < 0) e = find_entry(b, a);
      if (e < 0) {  // a pair that touched at the last step is now beyond the skin: see lost_pairs()
        ++lost_pairs_;
        continue;
      }
      xi_[static_cast<std::size_t>(e)] = h;
    }
  }
}

}  // namespace dem2d
