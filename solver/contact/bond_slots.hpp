#pragma once
// The bonds (contact/bonds.hpp) as the bond pass reads them (sim/bond_pass.cpp): in the order of the
// lower of their two current disc indices ("near" disc), so that consecutive bonds touch nearby
// discs in memory, with the values that do not change between neighbour-list rebuilds (the discs,
// the rest length, sqrt(m_eff), the blow-up limit) copied in that order. A bond's law reads the same
// from either end: fn, ft (the force on the far disc along t = (-n_y, n_x), n from the near disc to
// the far one) and xi do not change when its two discs swap roles.
// Rebuilt with the neighbour list (bonds change only at rebuilds), O(discs + bonds).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "contact/bonds.hpp"

namespace dem2d {

class BondSlots {
 public:
  // inv_mass, radius: of every disc (current indices); overlap_limit: the blow-up's fraction of the
  // smaller radius that a bond's |L0 - d| may not exceed (contacts' rule).
  void build(std::size_t discs, const Bonds& bonds, const std::vector<double>& inv_mass, const std::vector<double>& radius,
             double overlap_limit) {
    const std::size_t nb = bonds.size();
    std::vector<std::int32_t>& first = scratch_;  // counting sort by near disc
    first.assign(discs + 1, 0);
    for (std::size_t k = 0; k < nb; ++k) ++first[static_cast<std::size_t>(near_of(bonds, k)) + 1];
    for (std::size_t i = 0; i < discs; ++i) first[i + 1] += first[i];
    bond_.resize(nb);
    near_.resize(nb);
    far_.resize(nb);
    rest_.resize(nb);
    meff_sqrt_.resize(nb);
    limit_.resize(nb);
    for (std::size_t k = 0; k < nb; ++k) {
      const std::int32_t a = near_of(bonds, k), b = bonds.i[k] == a ? bonds.j[k] : bonds.i[k];
      const std::size_t s = static_cast<std::size_t>(first[static_cast<std::size_t>(a)]++);
      const std::size_t ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
      bond_[s] = static_cast<std::int32_t>(k);
      near_[s] = a;
      far_[s] = b;
      rest_[s] = bonds.rest_length[k];
      // m_eff = 1 / (1/m_a + 1/m_b): the dashpots' c = 2 zeta sqrt(k m_eff) without a root per step
      meff_sqrt_[s] = 1.0 / std::sqrt(inv_mass[ia] + inv_mass[ib]);
      limit_[s] = overlap_limit * std::min(radius[ia], radius[ib]);
    }
  }
  // False after bonds were added or removed without a rebuild (tests edit them directly).
  bool fits(const Bonds& bonds) const { return bond_.size() == bonds.size(); }
  std::size_t size() const { return bond_.size(); }

  const std::int32_t* bond() const { return bond_.data(); }  // slot -> bond index k
  const std::int32_t* near() const { return near_.data(); }  // slot -> the lower disc index
  const std::int32_t* far() const { return far_.data(); }    // slot -> the other disc
  const double* rest_length() const { return rest_.data(); }
  const double* meff_sqrt() const { return meff_sqrt_.data(); }
  const double* deformation_limit() const { return limit_.data(); }  // m

 private:
  static std::int32_t near_of(const Bonds& b, std::size_t k) { return b.i[k] < b.j[k] ? b.i[k] : b.j[k]; }
  std::vector<std::int32_t> bond_, near_, far_, scratch_;
  std::vector<double> rest_, meff_sqrt_, limit_;
};

}  // namespace dem2d
