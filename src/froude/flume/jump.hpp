// Hydraulic-jump diagnostics: pure functions of particle positions/velocities (2D, Vec2 = (x, z), z up) or of
// binned profiles. Nothing here knows about the solver; every function takes plain data and returns plain data.
//
//  - surface_profile / depth_gauge: free-surface elevation, depth and surface velocity along the channel;
//  - RunningStats / ProfileAverager: time means and standard deviations ignoring NaNs;
//  - analyse_jump: toe, sequent depths, jump and roller lengths, Froude numbers, energy loss, Belanger check and
//    momentum balance from a (time-averaged) depth profile;
//  - velocity_profile: u(z), w(z) at a station; discharge: q through a vertical section; bed_shear_profile.
//
// Theory (shared/docs/validation-references.md, section 1): Belanger y2/y1 = (sqrt(1 + 8 F1^2) - 1)/2,
// E = y + q^2/(2 g y^2), head loss (y2 - y1)^3/(4 y1 y2), momentum per unit width (section 1.8).
#pragma once
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "froude/core/vec.hpp"

namespace froude::diagnostics {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Particle filter: empty = every particle; otherwise keep[i] != 0 marks particle i as free fluid to use.
using Mask = std::span<const char>;

// Bed elevation, a straight line: bed_z(x) = z0 + dzdx * x (dzdx < 0 for a bed falling downstream).
struct Bed {
  double z0 = 0.0;
  double dzdx = 0.0;
  double z(double x) const { return z0 + dzdx * x; }
};

// Uniform bins [x0 + i width, x0 + (i + 1) width), i = 0 .. n-1.
struct Bins {
  double x0 = 0.0;
  double width = 1.0;
  std::size_t n = 0;
  // Bins from x0 with n = ceil((x1 - x0)/width) (the last bin may reach past x1). Throws std::invalid_argument
  // unless width > 0 and x1 > x0.
  static Bins cover(double x0, double x1, double width);
  double centre(std::size_t i) const { return x0 + (static_cast<double>(i) + 0.5) * width; }
  std::vector<double> centres() const;
  std::optional<std::size_t> index(double x) const;  // the bin holding x; nullopt outside [x0, x0 + n width)
};

// ---------------------------------------------------------------------------------------------------------
// 1-2. Free surface.
// Definition, per bin: heights above the bed s_i = z_i - bed_z(x_i) of the bin's kept particles, sorted
// upwards. The *connected column* starts at the bed (s = 0) and takes particles upwards while each one is at
// most max_gap*dx above the highest particle taken so far (or above the bed, for the first); it stops at the
// first larger gap, so detached spray and droplets above a gap never set the surface. With s_top the top of
// the column:  depth = s_top + dx/2,  eta = bed_z(x_centre) + depth  (= z_top + dx/2 on a horizontal bed).
// Surface velocity u_s = mean horizontal velocity of the column particles with s >= s_top - top_band*dx.
// A bin with no column (no particle, or the lowest one more than max_gap*dx above the bed) gives NaN.
// Solids standing in the water (a porous array's cylinders, a block, a weir) are passed as `solids`
// (their wall particles' positions): they carry the column through themselves like water but never
// set its top, so the surface over a submerged obstacle is the water's, not the obstacle's foot.
struct SurfaceSpec {
  double dx = 0.0;        // particle spacing (> 0)
  Bed bed{};
  double max_gap = 2.5;   // largest vertical gap inside the column, in units of dx
  double top_band = 1.5;  // surface-velocity layer below the top particle, in units of dx
  std::span<const Vec2> solids{};  // wall particles of obstacles in the water (bridge the column)
  // Variable resolution (numerics.refinement): the particle spacing is `coarse_dx` outside the fine
  // window [fine_lo, fine_hi); there a bin's column gathers the particles within that spacing of
  // its centre (or the bin, if wider) and the gap and the top's half spacing are that spacing's.
  // coarse_dx = 0: uniform.
  double coarse_dx = 0.0, fine_lo = 0.0, fine_hi = 0.0;
  double dx_at(double x) const { return coarse_dx > 0.0 && !(x >= fine_lo && x < fine_hi) ? coarse_dx : dx; }
};

struct SurfaceProfile {
  Bins bins;
  std::vector<double> x;      // bin centres
  std::vector<double> eta;    // free-surface elevation (NaN where no column)
  std::vector<double> depth;  // eta - bed_z(x) (NaN where no column)
  std::vector<double> u_s;    // surface velocity (NaN where no column)
  std::vector<int> count;     // particles in the connected column
};

// Throws std::invalid_argument if velocities or a non-empty mask differ in size from positions, or dx <= 0.
SurfaceProfile surface_profile(std::span<const Vec2> positions, std::span<const Vec2> velocities,
                               const Bins& bins, const SurfaceSpec& spec, Mask keep = {});

struct SurfacePoint {
  double eta, depth, u_s;
  int count;
};
// Depth gauge at x: the same definition on one bin [x - dx, x + dx).
SurfacePoint depth_gauge(std::span<const Vec2> positions, std::span<const Vec2> velocities, double x,
                         const SurfaceSpec& spec, Mask keep = {});

// ---------------------------------------------------------------------------------------------------------
// 3. Time averaging (Welford's running mean and variance). NaN samples are skipped and not counted.
// stddev is the population standard deviation sqrt(sum (v - mean)^2 / n) (the rms fluctuation); mean and
// stddev are NaN when n = 0.
class RunningStats {
 public:
  void add(double v);
  std::size_t count() const { return n_; }
  double mean() const;
  double stddev() const;

 private:
  std::size_t n_ = 0;
  double mean_ = 0.0, m2_ = 0.0;
};

// Least-squares straight line x(t) through samples (NaN samples skipped): the drift of the toe over the
// averaging window. slope() is NaN with fewer than two distinct times.
class LinearTrend {
 public:
  void add(double t, double x);
  std::size_t count() const { return n_; }
  double slope() const;

 private:
  std::size_t n_ = 0;
  double t0_ = 0.0, st_ = 0.0, sx_ = 0.0, stt_ = 0.0, stx_ = 0.0;  // sums of t - t0 (for conditioning)
};

// Per-bin RunningStats. The first sample fixes the size; a sample of another size throws std::invalid_argument.
class ProfileAverager {
 public:
  void add(std::span<const double> sample);
  std::size_t size() const { return bins_.size(); }
  std::size_t samples() const { return samples_; }  // samples added (NaN or not)
  std::vector<double> mean() const;
  std::vector<double> stddev() const;
  std::vector<std::size_t> count() const;  // non-NaN samples per bin
  template <class Ar>
  void checkpoint_state(Ar& ar) {  // checkpoints (io/binary_archive.hpp)
    ar(bins_, samples_);
  }

 private:
  std::vector<RunningStats> bins_;
  std::size_t samples_ = 0;
};

// ---------------------------------------------------------------------------------------------------------
// 4. Jump analysis. Closed forms (validation-references 1.2, 1.8):
double belanger_ratio(double F1);                                // Y = (sqrt(1 + 8 F1^2) - 1)/2
// A jump whose toe moves downstream at c is steady in its own frame: Belanger with the approach Froude
// number (V1 - c)/sqrt(g y1) (the moving-surge relations, e.g. Chanson 2004, The Hydraulics of Open
// Channel Flow, section 3.2). c = 0 gives belanger_ratio(F1).
double belanger_ratio_moving(double V1, double y1, double c, double g);
// The sequent-depth ratio with the sections' Boussinesq momentum coefficients beta1, beta2 and hydrostatic
// pressure (Chow 1959, section 3-7): the largest root of Y^3 - (1 + 2 F1^2 beta1) Y + 2 F1^2 beta2 = 0;
// belanger_ratio(F1) for beta1 = beta2 = 1; NaN when the cubic has no root above its minimum at
// sqrt((1 + 2 F1^2 beta1)/3) (no subcritical conjugate: a tailwater profile too peaked for the stream).
double belanger_ratio_beta(double F1, double beta1, double beta2);
double belanger_loss_ratio(double F1);                           // (Y - 1)^3 / (4 Y (1 + F1^2/2))
double specific_energy(double y, double q, double g);            // E = y + q^2/(2 g y^2)
inline double critical_depth(double q, double g) { return std::cbrt(q * q / g); }  // y_c (Chow 1959, section 3-2)
double head_loss(double y1, double y2);                          // (y2 - y1)^3 / (4 y1 y2)
double momentum_function(double y, double q, double g);          // S = g y^2/2 + q^2/y  (m^3/s^2)
// Crest height P of a weir that passes q per unit width at critical depth y_c = (q^2/g)^(1/3) over its
// crest when the depth upstream is y: energy conserved from the approach to the crest,
// y + q^2/(2 g y^2) = P + 1.5 y_c (the critical-flow weir relation, Henderson 1966, Open Channel Flow,
// sections 2.3 and 6.5). q <= 0 gives P = y (no flow over a crest at the water line).
double weir_crest_for_depth(double y, double q, double g);
double momentum_defect(double y1, double y2, double q, double g);  // M = S1 - S2 = g(y1^2-y2^2)/2 + q^2(1/y1-1/y2)

struct Range {
  double lo = 0.0, hi = 0.0;  // closed interval [lo, hi] of bin centres
};
// Mean of the finite values v[i] whose bin centre x[i] lies in r (NaN if none): a section's depth.
double section_mean(std::span<const double> x, std::span<const double> v, Range r);

// Definitions (d = depth profile on bin centres x; only finite d is used):
//  - references: y1_ref = median d over y1_section if given, else over the first ref_fraction of the range;
//    y2_ref = median d over y2_section if given, else over the last ref_fraction. No jump if y2_ref < min_ratio y1_ref.
//  - toe: the first bin where d > y1_ref + toe_rise (y2_ref - y1_ref) and stays above for `persist` bins
//    (fewer at the end of the range); x_toe is interpolated linearly between that bin and the one before it.
//  - y1: mean d over y1_section if given, else over [b - y1_length y1_ref, b] (clipped to the range and to the
//    plateau's start), b = min(x_toe - y1_gap y1_ref, y1_end_max) or, if it lies upstream of that and at least one y1_ref past
//    the plateau's start, the plateau's end: the first persistent rise above y1_ref + plateau_rise (y2_ref -
//    y1_ref) after the first bin at or below that level (the plateau's start) within 2 (y1_gap + y1_length)
//    y1_ref of the toe. On a time-averaged profile whose
//    toe wanders, the averaged depth rises well ahead of the mean toe; plateau_rise = 0 turns the cut off.
//  - y2: mean d over y2_section if given, else over [x_e, x_e + y2_length y2_ref] (clipped), where x_e is the
//    provisional jump end computed with y2_ref in place of y2.
//  - jump end: the first bin downstream of the toe where d >= y1 + end_rise (y2 - y1) and stays so for `persist`
//    bins, interpolated like the toe; Lj = x_end - x_toe.
//  - roller: the last bin in [x_toe, x_end + roller_margin Lj] (to the range end if no jump end) where the mean
//    surface velocity u_s < 0; x_roller_end = the zero crossing of u_s after it (linear), Lr = x_roller_end - x_toe;
//    NaN if u_s is not given or never negative there.
//  - momentum: M = momentum_defect(y1, y2); the obstacle term F/rho (F = force per unit width of the fluid on the
//    obstacle and bed, N/m); residual = M - F/rho; closure = residual / max(|M|, |F/rho|) (0 if both are 0; it is
//    +-1 for any free jump with F = 0, so also residual_rel = residual / S1 with S1 = momentum_function(y1)).
struct JumpOptions {
  double g = 9.81;
  double rho = 1000.0;
  double obstacle_force = 0.0;  // N/m
  std::optional<Range> range;   // analysis range; default: the whole profile
  double ref_fraction = 0.2;
  double min_ratio = 1.1;
  double toe_rise = 0.1;
  double end_rise = 0.95;
  int persist = 3;
  double y1_gap = 1.0, y1_length = 5.0;  // units of y1_ref
  double plateau_rise = 0.03;            // fraction of the rise; 0: no plateau cut of the y1 section
  double y2_length = 3.0;                // units of y2_ref
  double roller_margin = 0.5;            // units of Lj
  std::optional<Range> y1_section, y2_section;
  // The automatic y1 section ends at or upstream of this x (analyse_averaged sets it where the flow
  // under the toe's excursions is not uniform); +inf: no limit.
  double y1_end_max = std::numeric_limits<double>::infinity();
  // Obstacles standing on the bed (x extents): the automatic y2 section starts downstream of any that
  // its start falls on or before within the section's length (over a block the flow is its jet).
  std::vector<Range> obstacles;
};

struct JumpAnalysis {
  bool toe_found = false, depths_found = false, end_found = false, roller_found = false;
  std::string message;  // empty if everything was found; otherwise the reasons, "; "-separated
  double y1_ref = kNaN, y2_ref = kNaN;
  double x_toe = kNaN, x_end = kNaN, x_roller_end = kNaN, Lj = kNaN, Lr = kNaN;
  Range y1_section{}, y2_section{};  // the sections actually averaged
  double y1 = kNaN, y2 = kNaN, V1 = kNaN, V2 = kNaN, F1 = kNaN, F2 = kNaN;
  double E1 = kNaN, E2 = kNaN, EL = kNaN, EL_over_E1 = kNaN;
  double Y_B = kNaN;                  // Belanger ratio for the measured F1
  double belanger_deviation = kNaN;   // (y2/y1)/Y_B - 1
  double EL_over_E1_belanger = kNaN;  // belanger_loss_ratio(F1)
  double head_loss_classical = kNaN;  // head_loss(y1, y2) (equals EL for exactly q-consistent depths)
  double M = kNaN, F_over_rho = kNaN, momentum_residual = kNaN, momentum_closure = kNaN,
         momentum_residual_rel = kNaN;
};

// x strictly increasing; depth (and u_s, if not empty) the same size as x, else std::invalid_argument.
JumpAnalysis analyse_jump(std::span<const double> x, std::span<const double> depth, double q,
                          const JumpOptions& options = {}, std::span<const double> u_s = {});

// ---------------------------------------------------------------------------------------------------------
// 5. Velocity profile at station x_s: kept particles with |x - x_s| <= half_width (default dx), heights
// s = z - bed_z(x_s) binned in [k dz, (k+1) dz); bins from the bed to `height` if given (fixed size, for time
// averaging with ProfileAverager on u or w), else to the highest particle + dx/2. Mean u, w per bin (NaN if empty).
struct VelocityProfileSpec {
  double x_s = 0.0;
  double dz = 0.0;  // > 0
  double dx = 0.0;  // > 0
  Bed bed{};
  std::optional<double> half_width;
  std::optional<double> height;
};
struct VelocityProfile {
  std::vector<double> z;  // bin-centre elevations bed_z(x_s) + (k + 1/2) dz
  std::vector<double> u, w;
  std::vector<int> count;
};
VelocityProfile velocity_profile(std::span<const Vec2> positions, std::span<const Vec2> velocities,
                                 const VelocityProfileSpec& spec, Mask keep = {});

// 6. Discharge per unit width through the vertical section x_s (m^2/s):
//   q = (1/Delta) sum_i (m_i/rho_i) u_i phi_i,  Delta = slab width (default 2 dx),
// phi_i = the fraction of the particle's cell [x_i - dx/2, x_i + dx/2] inside the slab [x_s - Delta/2, x_s + Delta/2]
// (1 inside, 0 outside: the hard-slab sum, without the jump of a whole column as it crosses the slab edge).
double discharge(std::span<const Vec2> positions, std::span<const Vec2> velocities, std::span<const double> masses,
                 std::span<const double> densities, double x_s, double dx, std::optional<double> slab_width = {},
                 Mask keep = {});

// 7. Bed shear stress tau_b = (sum of tangential wall forces per unit width f_t in the bin) / bin width (Pa),
// per bin; NaN where the bin holds no wall particle.
struct WallForceRow {
  double x;    // wall particle position along the bed
  double f_t;  // tangential (streamwise) force per unit width on it, N/m
};
std::vector<double> bed_shear_profile(std::span<const WallForceRow> rows, const Bins& bins);
// The modelled turbulent shear stress next to the bed, as the seed reads it from the SPS model (seed
// section 4.3.3, eqs. 12-13): per bin, the mean of rho_i (tau_xz/rho)_i over the fluid particles within
// `layer` above the bed, in Pa; NaN where a bin holds none.
struct NearBedRow {
  double x, z;  // particle position
  double tau;   // its shear stress tau_xz, Pa
};
std::vector<double> near_bed_stress_profile(std::span<const NearBedRow> rows, const Bins& bins, const Bed& bed,
                                            double layer);

}  // namespace froude::diagnostics
