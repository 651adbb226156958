#pragma once
// Breakage factor of Jensen et al. (2001), Section III, Eq. 4-5.
#include <vector>

namespace dem2d::clusters {

// A grain: one cluster or one free disc, with its mass and minimum caliper width (its "minimum
// diameter" D_i of Eq. 5).
struct Grain {
  double mass_kg = 0.0;
  double min_caliper_m = 0.0;
};

// The paper's D50, Eq. 5: D50 = sum(m_i D_i) / sum(m_i), the mass-weighted MEAN of the minimum
// caliper width over every cluster and free disc. It is not a median (Eq. 4's wording describes
// the sieve median; Eq. 5 is what the paper computes).
double paper_d50(const std::vector<Grain>& grains);

// The true mass median size. Grains are grouped by size into distinct sizes D_1 < ... < D_m; the
// cumulative mass curve F(D_k) = (mass of grains of size <= D_k) / (total mass) is drawn through
// the points (D_k, F(D_k)) joined by straight lines, as a sieve gradation curve. The median is the
// smallest D on that polyline with F = 0.5 (linear interpolation between the bracketing points);
// when F(D_1) >= 0.5 it is D_1.
double mass_median_size(const std::vector<Grain>& grains);

// Eq. 4: B = D50i / D50f (>= 1 when grains get smaller; 1 for an unbroken sample).
double breakage_factor(double d50_initial, double d50_final);

}  // namespace dem2d::clusters
