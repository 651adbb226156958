#include "boundaries/wall.hpp"

#include <cmath>

namespace dem2d {

double wall_envelope_distance(const Wall& w, double cx, double cy) {
  const double d = (cx - w.ox) * w.nx + (cy - w.oy) * w.ny;
  return w.shape == WallShape::flat ? d : d - w.height;
}

namespace {
// Closest point of segment a-b to c: parameter s in [0, 1].
double closest_on_segment(double ax, double ay, double bx, double by, double cx, double cy) {
  const double ex = bx - ax, ey = by - ay;
  const double s = ((cx - ax) * ex + (cy - ay) * ey) / (ex * ex + ey * ey);
  return s < 0 ? 0 : (s > 1 ? 1 : s);
}
}  // namespace

int wall_touches(const Wall& w, double periodic_width, double cx, double cy, double reach,
                 WallTouch* out, int max_out) {
  if (w.shape == WallShape::flat) {
    const double d = (cx - w.ox) * w.nx + (cy - w.oy) * w.ny;
    if (d >= reach) return 0;
    out[0] = {0, cx - d * w.nx, cy - d * w.ny, d};
    return 1;
  }
  // Sawtooth in its own frame: u along x from a valley, v along the facing normal.
  const double s = w.ny;  // +1 teeth up, -1 teeth down
  double u = cx - w.ox;
  const double v = (cy - w.oy) * s;
  if (v - w.height >= reach) return 0;
  const double P = w.period, H = w.height;
  const double k0 = std::floor(u / P);
  int count = 0;
  int last_tip = -1;
  // Segments of teeth k0-1 .. k0+1: rising face (valley k -> tip k), falling face (tip k -> valley k+1).
  for (int dk = -1; dk <= 1; ++dk) {
    const double k = k0 + dk;
    const double vx0 = k * P, tipx = k * P + 0.5 * P, vx1 = (k + 1) * P;
    for (int face = 0; face < 2; ++face) {
      const double ax = face == 0 ? vx0 : tipx, ay = face == 0 ? 0.0 : H;
      const double bx = face == 0 ? tipx : vx1, by = face == 0 ? H : 0.0;
      const double t = closest_on_segment(ax, ay, bx, by, u, v);
      const double px = ax + t * (bx - ax), py = ay + t * (by - ay);
      const double dist = std::hypot(u - px, v - py);
      if (dist >= reach) continue;
      const bool at_tip = (face == 0 && t >= 1.0) || (face == 1 && t <= 0.0);
      const bool at_valley = (face == 0 && t <= 0.0) || (face == 1 && t >= 1.0);
      if (at_valley) continue;  // a concave corner: the adjacent face carries the contact
      long tooth = static_cast<long>(k);
      if (w.teeth > 0) tooth = ((tooth % w.teeth) + w.teeth) % w.teeth;
      int feature;
      if (at_tip) {
        if (tooth == last_tip) continue;  // the tip seen from its second face
        last_tip = static_cast<int>(tooth);
        feature = 2 * static_cast<int>(tooth) + 1;
      } else {
        feature = 2 * (2 * static_cast<int>(tooth) + face);
      }
      if (count >= max_out) return count;
      double wx = px + w.ox;
      if (periodic_width > 0) wx += std::round((cx - wx) / periodic_width) * periodic_width;
      out[count++] = {feature, wx, w.oy + s * py, dist};
    }
  }
  return count;
}

}  // namespace dem2d
