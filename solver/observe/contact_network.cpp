#include "observe/contact_network.hpp"

#include <cmath>

namespace dem2d {

namespace {

bool glued(const GranularSample& s, int k) { return k >= 0 && s.discs[static_cast<std::size_t>(k)].glued_to >= 0; }

// Every measure of one network; region_of_disc / region_of_point give the network (index) a free
// disc / a contact point belongs to, or -1.
template <class DiscRegion, class PointRegion>
std::vector<ContactNetwork> networks(const GranularSample& s, std::size_t count, DiscRegion region_of_disc, PointRegion region_of_point) {
  std::vector<ContactNetwork> out(count);
  std::vector<int> links(s.discs.size(), 0);
  std::vector<double> fxx(count, 0.0), fxy(count, 0.0), fyy(count, 0.0);
  for (const SampleLink& l : s.links) {
    if (l.kind != SampleLink::wall && glued(s, l.i) && glued(s, l.j)) continue;  // inside a wall
    ++links[static_cast<std::size_t>(l.j)];
    if (l.i >= 0) ++links[static_cast<std::size_t>(l.i)];
    if (l.kind == SampleLink::wall) continue;
    const int r = region_of_point(l.py);
    if (r < 0) continue;
    ContactNetwork& n = out[static_cast<std::size_t>(r)];
    if (l.kind == SampleLink::bond) {
      ++n.bonds;
      continue;
    }
    ++n.contacts;
    n.sliding += l.sliding;
    fxx[static_cast<std::size_t>(r)] += l.nx * l.nx;
    fxy[static_cast<std::size_t>(r)] += l.nx * l.ny;
    fyy[static_cast<std::size_t>(r)] += l.ny * l.ny;
  }
  for (std::size_t k = 0; k < s.discs.size(); ++k) {
    if (s.discs[k].glued_to >= 0) continue;
    const int r = region_of_disc(s.discs[k].y);
    if (r < 0) continue;
    ContactNetwork& n = out[static_cast<std::size_t>(r)];
    ++n.discs;
    n.link_ends += static_cast<std::size_t>(links[k]);
    if (links[k] < 2) ++n.rattlers;
    else n.mechanical_ends += static_cast<std::size_t>(links[k]);
  }
  for (std::size_t r = 0; r < count; ++r)
    if (out[r].contacts > 0) {
      const double c = static_cast<double>(out[r].contacts);
      out[r].fabric = {fxx[r] / c, fxy[r] / c, fyy[r] / c};
    }
  return out;
}

}  // namespace

ContactNetwork contact_network(const GranularSample& s) {
  return networks(s, 1, [](double) { return 0; }, [](double) { return 0; })[0];
}

std::vector<ContactNetwork> band_networks(const GranularSample& s, const std::vector<Band>& bands) {
  const auto in = [&](double y) { return band_holding(bands, y); };
  return networks(s, bands.size(), in, in);
}

double Fabric::anisotropy() const {
  const double a = 0.5 * (xx - yy);
  return 2.0 * 2.0 * std::sqrt(a * a + xy * xy);  // a = 2 (F_1 - F_2), F_1 - F_2 = 2 sqrt(((xx - yy)/2)^2 + xy^2)
}

double Fabric::direction_deg() const {
  if (xx == 0 && xy == 0 && yy == 0) return 0.0;
  double deg = 0.5 * std::atan2(2.0 * xy, xx - yy) * 180.0 / M_PI;  // in (-90, 90]
  if (deg <= -90.0) deg += 180.0;
  return deg;
}

double ContactNetwork::coordination() const { return discs ? static_cast<double>(link_ends) / static_cast<double>(discs) : 0.0; }
double ContactNetwork::coordination_mechanical() const {
  return discs > rattlers ? static_cast<double>(mechanical_ends) / static_cast<double>(discs - rattlers) : 0.0;
}
double ContactNetwork::rattler_fraction() const { return discs ? static_cast<double>(rattlers) / static_cast<double>(discs) : 0.0; }
double ContactNetwork::sliding_fraction() const { return contacts ? static_cast<double>(sliding) / static_cast<double>(contacts) : 0.0; }

}  // namespace dem2d
