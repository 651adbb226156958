#pragma once
// Verlet neighbour list built from a cell grid (O(N)), periodic in x when a width is given.
//
// A pair (i, j) is listed when |x_j - x_i| < r_i + r_j + skin (minimum image in x) and no bond joins
// it (contact/bonded_pairs.hpp). The list stays
// valid while no disc has moved more than skin / 2 since the build (the caller tracks a bound).
// Each listed pair carries the tangential history xi of its contact; xi is zero while the discs do
// not touch and survives rebuilds and re-sorting of the discs.
//
// On rebuild the discs may be re-sorted by cell so that neighbours sit close in memory; `order()`
// then gives, for every new index, the old index. Cells are numbered in vertical strips of
// kStripCells columns (rows within a strip, x fastest), so that the cells a row's stencil reaches
// stay within a few kB at any domain width; plain rows of a wide domain do not fit the L1 cache
// (bench at N = 10800: 80 cells per row).
#include <cstdint>
#include <vector>

#include "contact/bonded_pairs.hpp"
#include "core/discs.hpp"

namespace dem2d {

class NeighbourList {
 public:
  // periodic_width <= 0: not periodic.
  void configure(double periodic_width, double skin, bool sort_discs);

  // Rebuilds the list; re-sorts `discs` when configured to. Returns true if discs were re-sorted.
  // The pairs `bonded` names (by persistent id) are left out: their bonds hold them.
  bool rebuild(Discs& discs, const BondedPairs& bonded = BondedPairs());

  // CSR half list: partners of disc i are partner[start[i] .. start[i+1]).
  const std::vector<std::int32_t>& start() const { return start_; }
  const std::vector<std::int32_t>& partner() const { return partner_; }
  std::vector<double>& history() { return xi_; }
  const std::vector<double>& history() const { return xi_; }
  std::size_t pair_count() const { return partner_.size(); }

  // After a re-sorting rebuild: order()[new index] = old index.
  const std::vector<std::int32_t>& order() const { return order_; }
  const std::vector<std::int32_t>& inverse_order() const { return inverse_; }

  double skin() const { return skin_; }
  double periodic_width() const { return width_; }
  std::int64_t rebuild_count() const { return rebuilds_; }
  // Pairs with a tangential history (touching at the last step) that the last rebuild found farther
  // apart than the skin: their discs separated by more than the skin in one step, which only a
  // numerical blow-up does (the simulation reports it as one).
  std::size_t lost_pairs() const { return lost_pairs_; }

  // Restores a previously saved list (checkpoints): the pairs and their history, exactly.
  void restore(std::vector<std::int32_t> start, std::vector<std::int32_t> partner, std::vector<double> xi, std::int64_t rebuilds);

 private:
  static constexpr int kStripCells = 16;
  int cell_id(int cx, int cy) const;
  void cell_coords(int id, int& cx, int& cy) const;
  void sort_by_cell(Discs& discs);
  void build_pairs(const Discs& discs, const BondedPairs& bonded);
  void carry_history(bool resorted);

  double width_ = 0, skin_ = 0;
  bool sort_ = true;
  std::int64_t rebuilds_ = 0;
  std::size_t lost_pairs_ = 0;

  // grid
  double cell_ = 0, y0_ = 0, x0_ = 0;
  int ncx_ = 1, ncy_ = 1;
  std::vector<std::int32_t> cell_of_, cell_start_, order_, inverse_, counts_;

  // list (current and the one it replaces, for history transfer)
  std::vector<std::int32_t> start_, partner_, old_start_, old_partner_;
  std::vector<double> xi_, old_xi_;
  std::vector<double> scratch_d_;
  std::vector<std::int32_t> scratch_i_;
  std::vector<std::uint8_t> scratch_u8_;
  std::vector<double>& scratch_for(const std::vector<double>&) { return scratch_d_; }
  std::vector<std::int32_t>& scratch_for(const std::vector<std::int32_t>&) { return scratch_i_; }
  std::vector<std::uint8_t>& scratch_for(const std::vector<std::uint8_t>&) { return scratch_u8_; }
};

}  // namespace dem2d
