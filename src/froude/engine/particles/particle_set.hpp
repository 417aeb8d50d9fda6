// Structure-of-arrays particle storage. Each field is its own contiguous array (positions and
// velocities as Vec<Dim>, in double), so loops stream through memory and the same layout can later be
// mirrored on a GPU. Fluid and wall particles are separate sets. Every per-particle array is listed
// in for_each_field(), so re-sorting by cell and removing particles touch all of them.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "froude/core/vec.hpp"

namespace froude {

namespace detail {
template <class T>
void permute_array(std::vector<T>& a, const std::vector<std::uint32_t>& perm, std::vector<T>& scratch) {
  if (a.empty()) return;
  scratch.resize(a.size());
#pragma omp parallel for schedule(static) if (perm.size() >= 4096)
  for (std::size_t k = 0; k < perm.size(); ++k) scratch[k] = a[perm[k]];
  a.swap(scratch);
}
// The moves that fill each removed particle's place with the last kept one (dst, src), and the size
// left: removing r of n particles moves at most r, where keeping the order moves every one after the
// first removed.
inline std::size_t fill_holes_plan(const std::vector<char>& keep, std::vector<std::pair<std::uint32_t, std::uint32_t>>& moves) {
  moves.clear();
  std::size_t lo = 0, hi = keep.size();
  for (;;) {
    while (lo < hi && keep[lo]) ++lo;        // [0, lo) kept and in place
    while (hi > lo && !keep[hi - 1]) --hi;   // [hi, n) removed or moved
    if (lo >= hi) return lo;
    moves.emplace_back(static_cast<std::uint32_t>(lo++), static_cast<std::uint32_t>(--hi));
  }
}
template <class T>
void fill_holes_array(std::vector<T>& a, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& moves, std::size_t n) {
  if (a.empty()) return;
  for (const auto& [dst, src] : moves) a[dst] = a[src];
  a.resize(n);
}
template <class T>
void compact_array(std::vector<T>& a, const std::vector<char>& keep) {
  if (a.empty()) return;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (keep[i]) a[n++] = a[i];
  a.resize(n);
}

template <class T>
void append_kept_array(std::vector<T>& a, const std::vector<T>& b, const std::vector<char>& keep) {
  if (b.empty()) return;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (keep[i]) a.push_back(b[i]);
}

// Whole-set operations, over every array a set lists in for_each_field (FluidSet, WallSet).
template <class Derived>
struct ParticleArrays {
  void resize(std::size_t n) {
    self().for_each_field([n](auto& a) { a.resize(n); });
  }
  void permute(const std::vector<std::uint32_t>& perm) {
    self().for_each_field([&](auto& a) {
      std::decay_t<decltype(a)> scratch;
      permute_array(a, perm, scratch);
    });
  }
  void compact(const std::vector<char>& keep) {
    self().for_each_field([&](auto& a) { compact_array(a, keep); });
  }
  // Remove the particles with keep[i] == 0, each place filled by the last kept particle: the order
  // of the rest is not kept (the periodic sort by cell restores it), and the moves are the removed
  // count, not the set's size.
  void remove_unordered(const std::vector<char>& keep) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> moves;
    const std::size_t n = detail::fill_holes_plan(keep, moves);
    self().for_each_field([&](auto& a) { detail::fill_holes_array(a, moves, n); });
  }
  // Append every particle of `other` (a set of the same kind), field by field.
  void append(Derived& other) {
    std::vector<void*> src;
    other.for_each_field([&](auto& a) { src.push_back(&a); });
    std::size_t k = 0;
    self().for_each_field([&](auto& a) {
      const auto& b = *static_cast<std::remove_reference_t<decltype(a)>*>(src[k++]);
      a.insert(a.end(), b.begin(), b.end());
    });
  }
  // Append the particles i of `other` with keep[i] != 0 (other's fields are only read; a field that is
  // empty there, unused, is left as it is).
  void append_kept(const Derived& other, const std::vector<char>& keep) {
    std::vector<const void*> src;
    const_cast<Derived&>(other).for_each_field([&](auto& a) { src.push_back(&a); });
    std::size_t k = 0;
    self().for_each_field([&](auto& a) {
      append_kept_array(a, *static_cast<const std::remove_reference_t<decltype(a)>*>(src[k++]), keep);
    });
  }
  // Release the capacity beyond the size (after a set was cut down to a part of itself).
  void shrink() {
    self().for_each_field([](auto& a) { a.shrink_to_fit(); });
  }

 private:
  Derived& self() { return static_cast<Derived&>(*this); }
};
}  // namespace detail

template <int Dim>
struct FluidSet : detail::ParticleArrays<FluidSet<Dim>> {
  using V = Vec<Dim>;
  // State.
  std::vector<V> x, v;                 // position (m), velocity (m/s)
  std::vector<double> rho, mass;       // density (kg/m^3), mass (kg per metre in 2D)
  std::vector<double> p, c;            // pressure (Pa) and sound speed (m/s), from the EoS
  std::vector<std::int64_t> id;        // creation index, stable across re-sorting
  std::vector<std::int8_t> zone;       // 0 fluid; buffers (inlet, outlet, coupling) move kinematically
  // Rates from the last force sweep.
  std::vector<V> acc;                  // dv/dt, gravity included
  std::vector<V> vmove;                // dx/dt: v + XSPH correction (seed eq. 9)
  std::vector<double> drho;            // drho/dt (continuity, seed eq. 4)
  // Integrator storage: state at the start of the step and rate history.
  std::vector<V> x_n, v_n, acc_n, acc_prev, vmove_n;
  std::vector<double> rho_n, drho_n, drho_prev;
  // SPS turbulence (Dalrymple & Rogers 2006): kinematic stress tau/rho (xx, zz, xz in 2D; symmetric
  // components in 3D) from the last sweep's velocity gradients, used by the next sweep; eddy viscosity.
  static constexpr int kSym = Dim * (Dim + 1) / 2;
  std::vector<std::array<double, kSym>> tau;
  std::vector<double> nu_t;

  std::size_t size() const { return x.size(); }

  template <class F>
  void for_each_field(F&& f) {
    f(x); f(v); f(acc); f(vmove); f(x_n); f(v_n); f(acc_n); f(acc_prev); f(vmove_n);
    f(rho); f(mass); f(p); f(c); f(drho); f(rho_n); f(drho_n); f(drho_prev);
    f(id); f(zone); f(tau); f(nu_t);
  }
  // Append the state and the rates (no integrator storage, which stays empty) of the particles i of `o`
  // with keep[i] != 0: a set to read, never to integrate (variable resolution's merged view).
  void append_kept_state(const FluidSet& o, const std::vector<char>& keep) {
    using detail::append_kept_array;
    append_kept_array(x, o.x, keep), append_kept_array(v, o.v, keep), append_kept_array(acc, o.acc, keep);
    append_kept_array(vmove, o.vmove, keep), append_kept_array(rho, o.rho, keep), append_kept_array(mass, o.mass, keep);
    append_kept_array(p, o.p, keep), append_kept_array(c, o.c, keep), append_kept_array(drho, o.drho, keep);
    append_kept_array(id, o.id, keep), append_kept_array(zone, o.zone, keep), append_kept_array(tau, o.tau, keep);
    append_kept_array(nu_t, o.nu_t, keep);
  }
};

// kZoneCoupled: a variable-resolution buffer (engine/refinement/): velocity and density interpolated
// from the other domain between steps, moved by the coupling (the sweep leaves its dx/dt alone).
inline constexpr std::int8_t kZoneFluid = 0, kZoneInlet = 1, kZoneOutlet = 2, kZoneCoupled = 3;
inline constexpr bool is_coupling_buffer(std::int8_t zone) { return zone == kZoneCoupled; }

// Wall particles. Dynamic walls (Crespo et al. 2007) use rho/p/c/mass/drho; Monaghan-Kos walls use
// the normal, tangent spacings and the two-sided flag. Walls do not move in this version; v is kept
// so that moving gates slot in.
template <int Dim>
struct WallSet : detail::ParticleArrays<WallSet<Dim>> {
  using V = Vec<Dim>;
  std::vector<V> x, v;
  std::vector<double> rho, mass, p, c, drho;
  std::vector<double> rho_n, drho_n, drho_prev;   // integrator storage (dynamic walls)
  std::vector<V> normal;               // unit normal pointing into the fluid (zero for two-sided dynamic walls)
  std::vector<double> db_minus, db_plus;  // Monaghan-Kos: distance to the previous / next particle of the chain;
                                          // dynamic walls: db_minus = distance behind the wall surface
  std::vector<char> two_sided;         // fluid on both sides: the normal flips to the fluid's side
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> body;      // index of the named body (flume feature) the particle belongs to

  std::size_t size() const { return x.size(); }
  template <class F>
  void for_each_field(F&& f) {
    f(x); f(v); f(normal); f(rho); f(mass); f(p); f(c); f(drho); f(rho_n); f(drho_n); f(drho_prev);
    f(db_minus); f(db_plus); f(two_sided); f(id); f(body);
  }
};

}  // namespace froude
