#pragma once
// Several doubles in one SIMD register, for the pair passes that compute several contacts or bonds
// at once (sim/disc_forces.cpp, sim/bond_pass.cpp): Lanes (two, SSE2, which every x86-64 CPU has)
// and Lanes4 (four, AVX; used only in functions compiled for AVX2 and chosen at run time). A
// formula written once as a template on T (double, Lanes or Lanes4) performs, in each lane, the IEEE
// operations of its double form in the same order: +, -, *, / and the square root are correctly
// rounded element by element, comparisons and the choice below move bits, and the build contracts
// no multiply-add (-ffp-contract=off), so every lane has the bits of the scalar form.
#include <emmintrin.h>

#include <cmath>
#include <cstring>

namespace dem2d {

// GCC's and Clang's vector types: +, -, *, / element-wise and with scalar operands, comparisons that
// give a mask per lane (all ones or all zeros) and the conditional c ? a : b on such masks. Plain
// vector types (not __m128d, whose may_alias attribute keeps it from being a template argument).
typedef double Lanes __attribute__((vector_size(16)));
typedef double Lanes4 __attribute__((vector_size(32)));
typedef long long LaneBits __attribute__((vector_size(16)));
typedef long long LaneBits4 __attribute__((vector_size(32)));

// True where the CPU has AVX2 and the passes run their four-lane forms (functions compiled with
// __attribute__((target("avx2")))), unless the environment sets DEM2D_SIMD=sse2: then the two-lane
// forms run (tests/speed/test_pair_lanes.sh compares both on one machine). Decided once per process.
bool four_lanes();

template <class T>
constexpr int lane_count = sizeof(T) / sizeof(double);

// The square root of each lane (std::sqrt per element: the compiler emits one sqrtpd / vsqrtpd).
inline double root(double x) { return std::sqrt(x); }
template <class V>
inline V root(V x) {
  V r;
  for (int l = 0; l < lane_count<V>; ++l) r[l] = std::sqrt(x[l]);
  return r;
}

// A constant in every lane.
template <class T>
inline T splat(double v) {
  if constexpr (lane_count<T> == 1) return v;
  else if constexpr (lane_count<T> == 2) return T{v, v};
  else return T{v, v, v, v};
}

template <class V>
struct LaneBitsOf;
template <>
struct LaneBitsOf<Lanes> { typedef LaneBits type; };
template <>
struct LaneBitsOf<Lanes4> { typedef LaneBits4 type; };

// |x|: the sign bit cleared, as std::fabs does
inline double magnitude(double x) { return std::fabs(x); }
template <class V>
inline V magnitude(V x) {
  typedef typename LaneBitsOf<V>::type Bits;
  return (V)((Bits)x & ~(Bits)splat<V>(-0.0));
}

// c ? a : b, lane by lane for a mask c (a comparison of lanes), a plain choice for a bool.
inline double choose(bool c, double a, double b) { return c ? a : b; }
template <class Mask, class V>
inline V choose(Mask c, V a, V b) { return c ? a : b; }

// The lanes f(0), f(1), ...: one value per lane gathered from wherever f reads it.
template <class T, class F>
inline T gather(F f) {
  if constexpr (lane_count<T> == 2) return T{f(0), f(1)};
  else return T{f(0), f(1), f(2), f(3)};
}

// The lanes of p[0], p[1], ... (an unaligned load; p need not be aligned).
template <class T>
inline T load(const double* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// p[0], p[1], ... = the lanes of v (p need not be aligned).
template <class T>
inline void store(double* p, T v) {
  std::memcpy(p, &v, sizeof v);
}

}  // namespace dem2d
