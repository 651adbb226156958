#include "boundaries/wall.hpp"

#include <cmath>

namespace dem2d {

double wall_envelope_distance(const Wall& w, double cx, double cy) {
  const double d = (cx - w.ox) * w.nx + (cy - w.oy) * w.ny;
  return w.shape == WallShape::flat ? d : d - w.height;
}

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
  // Each tooth k: a rising face (valley k -> tip k) and a falling face (tip k -> valley k+1). A face
  // touches where the centre projects inside it; the convex tip touches only where the centre lies
  // in its normal cone, i.e. beyond the end of both faces (otherwise the closer face carries the
  // contact and the tip would count it twice); the concave valleys never do.
  // hypot only for a feature within reach: the squared distance rules out the rest first, with a
  // margin far above its rounding so that the test on hypot's distance alone decides (bit-identical)
  const double reach2 = reach * reach * (1.0 + 1e-9);
  auto near = [&](double dx, double dy) { return dx * dx + dy * dy < reach2; };
  auto emit = [&](int feature, double px, double py, double dist) {
    if (count >= max_out) return;
    double wx = px + w.ox;
    if (periodic_width > 0) wx += std::round((cx - wx) / periodic_width) * periodic_width;
    out[count++] = {feature, wx, w.oy + s * py, dist};
  };
  for (int dk = -1; dk <= 1; ++dk) {
    const double k = k0 + dk;
    const double vx0 = k * P, tipx = k * P + 0.5 * P;
    long tooth = static_cast<long>(k);
    if (w.teeth > 0) tooth = ((tooth % w.teeth) + w.teeth) % w.teeth;
    // projections on the rising face (vx0,0)->(tipx,H) and the falling face (tipx,H)->(tipx+P/2,0)
    const double ex = 0.5 * P, len2 = ex * ex + H * H;
    const double ta = ((u - vx0) * ex + v * H) / len2;
    const double tb = ((u - tipx) * ex - (v - H) * H) / len2;
    if (ta > 0 && ta < 1) {
      const double px = vx0 + ta * ex, py = ta * H;
      if (near(u - px, v - py)) {
        const double dist = std::hypot(u - px, v - py);
        if (dist < reach) emit(2 * (2 * static_cast<int>(tooth)), px, py, dist);
      }
    }
    if (tb > 0 && tb < 1) {
      const double px = tipx + tb * ex, py = H - tb * H;
      if (near(u - px, v - py)) {
        const double dist = std::hypot(u - px, v - py);
        if (dist < reach) emit(2 * (2 * static_cast<int>(tooth) + 1), px, py, dist);
      }
    }
    if (ta >= 1 && tb <= 0 && near(u - tipx, v - H)) {
      const double dist = std::hypot(u - tipx, v - H);
      if (dist < reach) emit(2 * static_cast<int>(tooth) + 1, tipx, H, dist);
    }
  }
  return count;
}

}  // namespace dem2d
