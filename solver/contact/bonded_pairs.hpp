#pragma once
// The bonded pairs: a bonded pair is held by its bond (contact/bonds.hpp), not by the contact law, so
// the neighbour search leaves it out of the contact list. Every other pair touches through an
// ordinary contact, also two discs of one bonded group or cluster that no bond joins. Kept by
// persistent disc id (ids survive the re-sorting of the discs), as a CSR list of each disc's bond
// partners: a disc has a handful of bonds, so a look-up is a short scan. Built at each neighbour-list
// rebuild (bonds change only then), O(number of discs + bonds).
#include <cstdint>
#include <vector>

namespace dem2d {

class BondedPairs {
 public:
  // discs: the number of persistent ids; a[k], b[k]: the ids of bond k.
  void build(std::size_t discs, const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b) {
    start_.assign(discs + 1, 0);
    for (std::size_t k = 0; k < a.size(); ++k) {
      ++start_[static_cast<std::size_t>(a[k]) + 1];
      ++start_[static_cast<std::size_t>(b[k]) + 1];
    }
    for (std::size_t i = 0; i < discs; ++i) start_[i + 1] += start_[i];
    partner_.resize(2 * a.size());
    std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t k = 0; k < a.size(); ++k) {
      partner_[static_cast<std::size_t>(fill[static_cast<std::size_t>(a[k])]++)] = b[k];
      partner_[static_cast<std::size_t>(fill[static_cast<std::size_t>(b[k])]++)] = a[k];
    }
  }
  bool any() const { return !partner_.empty(); }
  bool bonded(std::int32_t id_a, std::int32_t id_b) const {
    if (partner_.empty()) return false;
    const std::size_t a = static_cast<std::size_t>(id_a);
    for (std::int32_t k = start_[a]; k < start_[a + 1]; ++k)
      if (partner_[static_cast<std::size_t>(k)] == id_b) return true;
    return false;
  }

 private:
  std::vector<std::int32_t> start_, partner_;
};

}  // namespace dem2d
