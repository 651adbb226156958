#include "observe/cg_kernel.hpp"

#include <algorithm>
#include <cmath>

namespace dem2d {

namespace {
const double kGaussCut = 3.0;
const double kGaussNorm = std::erf(kGaussCut / std::sqrt(2.0));  // the mass of the uncut Gaussian within 3 w
const double kLucyCut = std::sqrt(21.0 / 2.0);
}  // namespace

double CgKernel::cutoff() const { return (type == gauss ? kGaussCut : kLucyCut) * width; }

double CgKernel::density(double u) const {
  const double a = std::fabs(u), c = cutoff();
  if (type == gauss) return a <= c ? std::exp(-0.5 * u * u / (width * width)) / (std::sqrt(2.0 * M_PI) * width * kGaussNorm) : 0.0;
  if (a >= c) return 0.0;
  const double s = a / c, t = 1.0 - s;
  return 1.25 / c * (1.0 + 3.0 * s) * t * t * t;
}

double CgKernel::integral(double u) const {
  const double c = cutoff();
  if (type == gauss) {
    const double v = std::clamp(u, -c, c);
    return 0.5 * (1.0 + std::erf(v / (std::sqrt(2.0) * width)) / kGaussNorm);
  }
  // 5/4 int_0^s (1 - 6 x^2 + 8 x^3 - 3 x^4) dx = 5/4 (s - 2 s^3 + 2 s^4 - 3 s^5 / 5), 1/2 at s = 1
  const double s = std::min(std::fabs(u) / c, 1.0);
  const double half = 1.25 * (s - 2 * s * s * s + 2 * s * s * s * s - 0.6 * s * s * s * s * s);
  return u < 0 ? 0.5 - half : 0.5 + half;
}

}  // namespace dem2d
