// The coupling's per-domain helpers (coupling_domain.hpp): the rows of an interface, the buffer's
// dry columns and the rows' neighbour bins.
#include "froude/engine/refinement/coupling_domain.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "froude/engine/particles/select_indices.hpp"

namespace froude::refinement {

void RowNeighbours::add(const V& x) {
  const long r = row(x[1]);
  if (r >= 0) bins_[static_cast<std::size_t>(r)].push_back(x);
}

bool RowNeighbours::clear_of_all(const V& x, double distance) const {
  const long r = row(x[1]);
  if (r < 0) return true;
  const double d2 = distance * distance;
  const auto lo = static_cast<std::size_t>(std::max(r - 1, 0L));
  const auto hi = std::min(static_cast<std::size_t>(r + 1), bins_.size() - 1);
  for (std::size_t k = lo; k <= hi; ++k)
    for (const V& y : bins_[k])
      if (norm2(x - y) < d2) return false;
  return true;
}

std::vector<std::size_t> crowded_buffer(const Domain& d, const std::vector<V>& x, const std::vector<std::int8_t>& zone,
                                        double distance) {
  struct Candidate {
    double out;
    std::size_t i, q;
  };
  std::vector<Candidate> in_buffer;
  const auto buffer = select_indices(x.size(), [&](std::size_t i) { return is_coupling_buffer(zone[i]); });
  for (const std::size_t i : buffer) {
    const Interface& face = d.nearest(x[i][0]);
    const double out = face.outside(x[i][0]);
    if (out >= 0.0 && out < face.L)
      in_buffer.push_back({out, i, static_cast<std::size_t>(&face - d.faces.data())});
  }
  std::sort(in_buffer.begin(), in_buffer.end(),
            [](const Candidate& a, const Candidate& b) { return a.out < b.out || (a.out == b.out && a.i < b.i); });
  std::vector<RowNeighbours> kept;
  for (std::size_t q = 0; q < d.faces.size(); ++q) kept.push_back(d.row_bins(q));
  std::vector<std::size_t> crowded;
  for (const Candidate& c : in_buffer) {
    if (kept[c.q].clear_of_all(x[c.i], distance))
      kept[c.q].add(x[c.i]);
    else
      crowded.push_back(c.i);
  }
  std::sort(crowded.begin(), crowded.end());
  return crowded;
}

void make_rows(Domain& d, double z_top) {
  const auto& f = d.engine->coupling_fluid();
  d.rows.assign(d.faces.size(), {});
  for (std::size_t q = 0; q < d.faces.size(); ++q) {
    const Interface& face = d.faces[q];
    double z0 = 1e300;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (is_coupling_buffer(f.zone[i]) && &d.nearest(f.x[i][0]) == &face) z0 = std::min(z0, f.x[i][1]);
    if (!(z0 < 1e300)) continue;
    for (double z = z0; z < z_top - 0.5 * d.dx; z += d.dx)
      d.rows[q].push_back(Row{V{{face.X - face.side * 0.5 * d.dx, z}}, {}, 0.0});
  }
}

void extend_columns(Domain& d, double z_top, double rho0) {
  auto& f = d.engine->coupling_fluid();
  std::map<long, std::pair<double, double>> top;  // column (x / dx rounded) -> (x, highest z)
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.zone[i] != kZoneCoupled) continue;
    const long c = std::lround(f.x[i][0] / d.dx);
    auto it = top.find(c);
    if (it == top.end()) top[c] = {f.x[i][0], f.x[i][1]};
    else it->second.second = std::max(it->second.second, f.x[i][1]);
  }
  std::vector<V> add;
  for (const auto& [c, xz] : top)
    for (double z = xz.second + d.dx; z < z_top - 0.5 * d.dx; z += d.dx) add.push_back(V{{xz.first, z}});
  if (add.empty()) return;
  const std::size_t first = d.engine->coupling_append(add.size());
  auto& F = d.engine->coupling_fluid();
  for (std::size_t k = 0; k < add.size(); ++k) {
    const std::size_t i = first + k;
    F.x[i] = F.x_n[i] = add[k];
    F.v[i] = F.v_n[i] = F.vmove[i] = F.vmove_n[i] = V{};
    F.acc[i] = F.acc_n[i] = F.acc_prev[i] = V{};
    F.drho[i] = F.drho_n[i] = F.drho_prev[i] = 0.0;
    F.rho[i] = F.rho_n[i] = rho0;
    F.mass[i] = 0.0;
    F.tau[i] = {};
    F.nu_t[i] = 0.0;
    F.zone[i] = kZoneCoupled;
  }
}

}  // namespace froude::refinement
