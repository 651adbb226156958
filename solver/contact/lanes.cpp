#include "contact/lanes.hpp"

#include <cstdlib>
#include <string>

namespace dem2d {

bool four_lanes() {
  static const bool yes = [] {
    __builtin_cpu_init();
    const char* forced = std::getenv("DEM2D_SIMD");
    return __builtin_cpu_supports("avx2") && !(forced && std::string(forced) == "sse2");
  }();
  return yes;
}

}  // namespace dem2d
