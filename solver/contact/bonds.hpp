#pragma once
// Intra-cluster bonds (paper section I.A: the contact "flag"): linear elastic springs in the normal
// AND tangential directions between two touching discs of one cluster; tension allowed, no Coulomb
// limit ("the force computation terminates after the linear-elastic predictor"). Dashpots with the
// scene's damping ratios act on both directions. A bond never adds sliding work (Eq. 2 excludes
// intra-cluster contacts).
//   fn = kn (L0 - d) + cn delta_dot        (L0: centre distance when the bond was made, zero overlap)
//   xi += vt dt,  ft = -kt xi - ct vt
#include <cstdint>
#include <vector>

namespace dem2d {

template <class T = double>
struct BondForce {
  T fn;            // normal force, compression positive, N
  T ft;            // tangential force on the far disc along t, N
  T viscous_work;  // energy taken by both dashpots this step, J (>= 0)
};

// delta = L0 - d (compression positive); delta_dot, vt: the pair's rates (contact/pair_kinematics.hpp);
// cn, ct: the dashpots; xi: the tangential spring (updated). T: double or a SIMD pack of doubles.
template <class T>
inline BondForce<T> bond_force(T delta, T delta_dot, T vt, double dt, double kn, double kt, T cn, T ct, T& xi) {
  xi = xi + vt * dt;
  BondForce<T> f;
  f.fn = kn * delta + cn * delta_dot;
  f.ft = -kt * xi - ct * vt;
  f.viscous_work = (cn * delta_dot * delta_dot + ct * vt * vt) * dt;
  return f;
}

struct Bonds {
  std::vector<std::int32_t> i, j;  // disc indices (kept current when discs are re-sorted)
  std::vector<double> rest_length; // m
  std::vector<double> xi;          // tangential spring displacement, m
  std::vector<std::int32_t> cluster;  // owning cluster
  std::vector<double> fn, ft;      // normal (tension negative) and tangential force at the last step, N
  double kn = 0, kt = 0, zeta_n = 0, zeta_t = 0;

  std::size_t size() const { return i.size(); }
  void add(std::int32_t a, std::int32_t b, double length, std::int32_t owner) {
    i.push_back(a);
    j.push_back(b);
    rest_length.push_back(length);
    xi.push_back(0.0);
    cluster.push_back(owner);
    fn.push_back(0.0);
    ft.push_back(0.0);
  }
  // Removes every bond for which drop(k) is true, keeping the order of the rest.
  template <class Pred>
  void remove_if(Pred drop) {
    std::size_t w = 0;
    for (std::size_t k = 0; k < size(); ++k) {
      if (drop(k)) continue;
      i[w] = i[k]; j[w] = j[k]; rest_length[w] = rest_length[k]; xi[w] = xi[k]; cluster[w] = cluster[k];
      fn[w] = fn[k]; ft[w] = ft[k];
      ++w;
    }
    i.resize(w); j.resize(w); rest_length.resize(w); xi.resize(w); cluster.resize(w); fn.resize(w); ft.resize(w);
  }
};

}  // namespace dem2d
