// Name <-> enum tables for every option enum of the case format (case.hpp). The first entry that maps
// to a value is its canonical name (used by to_string and the echo); later entries are aliases
// ("quintic" for wendland_c2). The parser and the error messages read the same tables.
#pragma once
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "froude/case/case.hpp"

namespace froude {

template <class E>
struct EnumName {
  std::string_view name;
  E value;
};

namespace enum_tables {
inline constexpr std::array<EnumName<KernelKind>, 3> kernel{{
    {"wendland_c2", KernelKind::wendland_c2},
    {"quintic", KernelKind::wendland_c2},  // alias: the Wendland C2 kernel is a quintic
    {"cubic_spline", KernelKind::cubic_spline},
}};
inline constexpr std::array<EnumName<IntegratorKind>, 4> integrator{{
    {"symplectic", IntegratorKind::symplectic},
    {"predictor_corrector", IntegratorKind::predictor_corrector},
    {"beeman", IntegratorKind::beeman},
    {"verlet", IntegratorKind::verlet},
}};
inline constexpr std::array<EnumName<Precision>, 2> precision{{
    {"double", Precision::double_},
    {"mixed", Precision::mixed},
}};
inline constexpr std::array<EnumName<BeemanPosition>, 2> beeman_position{{
    {"sphysics", BeemanPosition::sphysics},
    {"textbook", BeemanPosition::textbook},
}};
inline constexpr std::array<EnumName<BeemanStart>, 2> beeman_start{{
    {"priming_step", BeemanStart::priming_step},
    {"copy_rates", BeemanStart::copy_rates},
}};
inline constexpr std::array<EnumName<DensityDiffusion>, 3> density_diffusion{{
    {"none", DensityDiffusion::none},
    {"molteni_colagrossi", DensityDiffusion::molteni_colagrossi},
    {"fourtakas", DensityDiffusion::fourtakas},
}};
inline constexpr std::array<EnumName<Periodicity>, 4> periodicity{{
    {"none", Periodicity::none},
    {"x", Periodicity::x},
    {"z", Periodicity::z},
    {"xz", Periodicity::xz},
}};
inline constexpr std::array<EnumName<FlumeEnd>, 2> flume_end{{
    {"wall", FlumeEnd::wall},
    {"open", FlumeEnd::open},
}};
inline constexpr std::array<EnumName<Turbulence>, 2> turbulence{{
    {"none", Turbulence::none},
    {"sps", Turbulence::sps},
}};
inline constexpr std::array<EnumName<DensityFilterKind>, 3> density_filter{{
    {"none", DensityFilterKind::none},
    {"shepard", DensityFilterKind::shepard},
    {"mls", DensityFilterKind::mls},
}};
inline constexpr std::array<EnumName<WallDensity>, 2> wall_density{{
    {"continuity", WallDensity::continuity},
    {"mdbc", WallDensity::mdbc},
}};
inline constexpr std::array<EnumName<VolumeCorrection>, 2> volume_correction{{
    {"none", VolumeCorrection::none},
    {"summation", VolumeCorrection::summation},
}};
inline constexpr std::array<EnumName<DensityOut>, 2> density_out{{
    {"stop", DensityOut::stop},
    {"remove", DensityOut::remove},
}};
inline constexpr std::array<EnumName<WallKind>, 2> walls{{
    {"dynamic", WallKind::dynamic},
    {"monaghan_kos", WallKind::monaghan_kos},
}};
inline constexpr std::array<EnumName<Lattice>, 2> lattice{{
    {"square", Lattice::square},
    {"staggered", Lattice::staggered},
}};
inline constexpr std::array<EnumName<PorousLayout>, 2> porous_layout{{
    {"tube_bank", PorousLayout::tube_bank},
    {"even_gaps", PorousLayout::even_gaps},
}};
inline constexpr std::array<EnumName<ShapeKind>, 3> shape{{
    {"box", ShapeKind::box},
    {"polygon", ShapeKind::polygon},
    {"polyline", ShapeKind::polyline},
}};
inline constexpr std::array<EnumName<ShapeKind>, 2> fluid_shape{{
    // [[fluid]] takes no polyline
    {"box", ShapeKind::box},
    {"polygon", ShapeKind::polygon},
}};
inline constexpr std::array<EnumName<FluidSide>, 5> fluid_side{{
    {"left", FluidSide::left},
    {"right", FluidSide::right},
    {"both", FluidSide::both},
    {"inside", FluidSide::inside},
    {"outside", FluidSide::outside},
}};
inline constexpr std::array<EnumName<FluidSide>, 3> closed_side{{
    // box and polygon walls
    {"inside", FluidSide::inside},
    {"outside", FluidSide::outside},
    {"both", FluidSide::both},
}};
inline constexpr std::array<EnumName<FluidSide>, 3> open_side{{
    // polyline walls
    {"left", FluidSide::left},
    {"right", FluidSide::right},
    {"both", FluidSide::both},
}};
inline constexpr std::array<EnumName<ProbeKind>, 3> probe{{
    {"pressure", ProbeKind::pressure},
    {"front", ProbeKind::front},
    {"depth", ProbeKind::depth},
}};
}  // namespace enum_tables

// The full table of an enum (overloads picked by the tag argument).
constexpr std::span<const EnumName<KernelKind>> enum_names(KernelKind) { return enum_tables::kernel; }
constexpr std::span<const EnumName<IntegratorKind>> enum_names(IntegratorKind) {
  return enum_tables::integrator;
}
constexpr std::span<const EnumName<Precision>> enum_names(Precision) { return enum_tables::precision; }
constexpr std::span<const EnumName<BeemanPosition>> enum_names(BeemanPosition) {
  return enum_tables::beeman_position;
}
constexpr std::span<const EnumName<BeemanStart>> enum_names(BeemanStart) { return enum_tables::beeman_start; }
constexpr std::span<const EnumName<WallKind>> enum_names(WallKind) { return enum_tables::walls; }
constexpr std::span<const EnumName<DensityFilterKind>> enum_names(DensityFilterKind) {
  return enum_tables::density_filter;
}
constexpr std::span<const EnumName<WallDensity>> enum_names(WallDensity) { return enum_tables::wall_density; }
constexpr std::span<const EnumName<VolumeCorrection>> enum_names(VolumeCorrection) {
  return enum_tables::volume_correction;
}
constexpr std::span<const EnumName<DensityOut>> enum_names(DensityOut) { return enum_tables::density_out; }
constexpr std::span<const EnumName<Periodicity>> enum_names(Periodicity) { return enum_tables::periodicity; }
constexpr std::span<const EnumName<Turbulence>> enum_names(Turbulence) { return enum_tables::turbulence; }
constexpr std::span<const EnumName<FlumeEnd>> enum_names(FlumeEnd) { return enum_tables::flume_end; }
constexpr std::span<const EnumName<DensityDiffusion>> enum_names(DensityDiffusion) {
  return enum_tables::density_diffusion;
}
constexpr std::span<const EnumName<Lattice>> enum_names(Lattice) { return enum_tables::lattice; }
constexpr std::span<const EnumName<PorousLayout>> enum_names(PorousLayout) { return enum_tables::porous_layout; }
constexpr std::span<const EnumName<ShapeKind>> enum_names(ShapeKind) { return enum_tables::shape; }
constexpr std::span<const EnumName<FluidSide>> enum_names(FluidSide) { return enum_tables::fluid_side; }
constexpr std::span<const EnumName<ProbeKind>> enum_names(ProbeKind) { return enum_tables::probe; }

// Canonical name of a value; "<invalid>" for a value outside the enum.
template <class E>
constexpr std::string_view enum_to_string(E value) {
  for (const auto& entry : enum_names(E{}))
    if (entry.value == value) return entry.name;
  return "<invalid>";
}

// Value named by `name` in `table` (aliases included); nullopt if none.
template <class E>
constexpr std::optional<E> enum_from_string(std::string_view name, std::span<const EnumName<E>> table) {
  for (const auto& entry : table)
    if (entry.name == name) return entry.value;
  return std::nullopt;
}
template <class E>
constexpr std::optional<E> enum_from_string(std::string_view name) {
  return enum_from_string<E>(name, enum_names(E{}));
}

// `"a", "b", "c"`: the names of a table, quoted, for error messages.
template <class E>
std::string enum_name_list(std::span<const EnumName<E>> table) {
  std::string out;
  for (const auto& entry : table) {
    if (!out.empty()) out += ", ";
    out += '"';
    out += entry.name;
    out += '"';
  }
  return out;
}

constexpr std::string_view to_string(KernelKind v) { return enum_to_string(v); }
constexpr std::string_view to_string(IntegratorKind v) { return enum_to_string(v); }
constexpr std::string_view to_string(Precision v) { return enum_to_string(v); }
constexpr std::string_view to_string(BeemanPosition v) { return enum_to_string(v); }
constexpr std::string_view to_string(BeemanStart v) { return enum_to_string(v); }
constexpr std::string_view to_string(WallKind v) { return enum_to_string(v); }
constexpr std::string_view to_string(DensityFilterKind v) { return enum_to_string(v); }
constexpr std::string_view to_string(VolumeCorrection v) { return enum_to_string(v); }
constexpr std::string_view to_string(WallDensity v) { return enum_to_string(v); }
constexpr std::string_view to_string(Periodicity v) { return enum_to_string(v); }
constexpr std::string_view to_string(DensityOut v) { return enum_to_string(v); }
constexpr std::string_view to_string(Turbulence v) { return enum_to_string(v); }
constexpr std::string_view to_string(FlumeEnd v) { return enum_to_string(v); }
constexpr std::string_view to_string(DensityDiffusion v) { return enum_to_string(v); }
constexpr std::string_view to_string(Lattice v) { return enum_to_string(v); }
constexpr std::string_view to_string(PorousLayout v) { return enum_to_string(v); }
constexpr std::string_view to_string(ShapeKind v) { return enum_to_string(v); }
constexpr std::string_view to_string(FluidSide v) { return enum_to_string(v); }
constexpr std::string_view to_string(ProbeKind v) { return enum_to_string(v); }

}  // namespace froude
