// The case file's schema: the tables of a case and the keys each allows (unknown keys are errors,
// named with their path and the allowed list). Shared by the reader (parse.cpp, parse_flume.cpp)
// and the --set override walker. Internal to the case layer.
#pragma once
#include <span>

#include "froude/case/toml_reader.hpp"

namespace froude::case_detail {

// The schema's tables (KeyDef::child).
enum Section : int {
  kRoot,
  kCase,
  kDomain,
  kPhysics,
  kMonaghanKos,
  kNumerics,
  kBeeman,
  kTime,
  kFluid,
  kWall,
  kProbe,
  kFlume,
  kReservoir,
  kGate,
  kWeir,
  kTailgate,
  kObstacle,
  kPorous,
  kInlet,
  kOutlet,
  kJump,
  kDerived  // [derived]: output only (the resolved-case echo of `froude check`); ignored on input
};

inline constexpr KeyDef kRootKeys[] = {{"case", kCase},         {"domain", kDomain},     {"physics", kPhysics},
                                {"numerics", kNumerics}, {"time", kTime},         {"fluid", kFluid, true},
                                {"wall", kWall, true},   {"probe", kProbe, true}, {"flume", kFlume},
                                {"jump", kJump},         {"derived", kDerived}};
inline constexpr KeyDef kCaseKeys[] = {{"name"}, {"description"}};
inline constexpr KeyDef kDomainKeys[] = {{"min"}, {"max"}, {"periodic"}};
inline constexpr KeyDef kPhysicsKeys[] = {{"gravity"},      {"rho0"},
                                   {"gamma"},        {"coef_sound"},
                                   {"h_swl"},        {"artificial_viscosity"},
                                   {"xsph_epsilon"}, {"density_diffusion"},
                                   {"wall_artificial_viscosity"}, {"wall_density_diffusion"},
                                   {"delta_sph"},    {"laminar_viscosity"},
                                   {"turbulence"},   {"monaghan_kos", kMonaghanKos}};
inline constexpr KeyDef kMonaghanKosKeys[] = {{"wall_viscosity"}, {"bed_level"}};
inline constexpr KeyDef kNumericsKeys[] = {{"dx"},         {"h_over_dx"},   {"kernel"},         {"integrator"},
                                    {"walls"},      {"cfl"},         {"dt_max"},         {"dt_min"},
                                    {"sort_every"}, {"wall_layers"}, {"density_filter"}, {"filter_every"},
                                    {"volume_correction"}, {"volume_correction_every"}, {"volume_correction_blend"},
                                    {"max_fluid_loss"}, {"max_particles"}, {"max_memory_gb"}, {"beeman", kBeeman}};
inline constexpr KeyDef kBeemanKeys[] = {{"position"}, {"start"}};
inline constexpr KeyDef kTimeKeys[] = {{"end"},               {"output_interval"}, {"series_interval"},
                                {"progress_interval"}, {"average_from"}};
inline constexpr KeyDef kFluidKeys[] = {{"shape"},   {"min"},     {"max"},     {"vertices"},
                                 {"lattice"}, {"surface"}, {"velocity"}};
inline constexpr KeyDef kWallKeys[] = {{"shape"},  {"min"},        {"max"},     {"open_top"},
                                {"points"}, {"fluid_side"}, {"velocity"}};
inline constexpr KeyDef kProbeKeys[] = {{"kind"}, {"name"}, {"at"}};
inline constexpr KeyDef kFlumeKeys[] = {{"length"},      {"wall_height"},         {"bed_slope"},      {"initial_depth"},
                                 {"jump_start"},  {"lattice"},             {"end"}, {"reservoir", kReservoir},
                                 {"sluice_gate", kGate}, {"weir", kWeir},  {"tailgate", kTailgate},
                                 {"obstacle", kObstacle}, {"porous", kPorous}, {"inlet", kInlet},
                                 {"outlet", kOutlet}};
inline constexpr KeyDef kReservoirKeys[] = {{"length"}, {"depth"}};
inline constexpr KeyDef kGateKeys[] = {{"x"}, {"opening"}, {"thickness"}, {"opening_times"}, {"openings"}};
inline constexpr KeyDef kWeirKeys[] = {{"x"}, {"crest"}, {"thickness"}};
inline constexpr KeyDef kTailgateKeys[] = {{"x"},           {"height"},        {"thickness"},  {"hold_depth"},
                                    {"depth_gauge_x"}, {"hold_toe_at"},   {"response_time"}, {"min_height"},
                                    {"max_height"}};
inline constexpr KeyDef kObstacleKeys[] = {{"x"}, {"thickness"}, {"height"}};
inline constexpr KeyDef kPorousKeys[] = {{"x"},    {"length"},   {"height"},            {"diameter"},
                                  {"rows"}, {"porosity"}, {"porosity_tolerance"}, {"layout"}};
inline constexpr KeyDef kInletKeys[] = {{"depth"},  {"velocity"},    {"froude"},           {"discharge"},
                                        {"length"}, {"hold_toe_at"}, {"toe_response_time"}, {"gate"}};
inline constexpr KeyDef kOutletKeys[] = {{"depth"}, {"length"}, {"hold_toe_at"}, {"toe_response_time"}};
inline constexpr KeyDef kJumpKeys[] = {{"x_range"},           {"bin"},
                                {"y1_section"},        {"y2_section"},
                                {"gauges"},            {"velocity_stations"},
                                {"discharge_sections"}};

inline std::span<const KeyDef> section_keys(int section) {
  switch (section) {
    case kRoot:
      return kRootKeys;
    case kCase:
      return kCaseKeys;
    case kDomain:
      return kDomainKeys;
    case kPhysics:
      return kPhysicsKeys;
    case kMonaghanKos:
      return kMonaghanKosKeys;
    case kNumerics:
      return kNumericsKeys;
    case kBeeman:
      return kBeemanKeys;
    case kTime:
      return kTimeKeys;
    case kFluid:
      return kFluidKeys;
    case kWall:
      return kWallKeys;
    case kProbe:
      return kProbeKeys;
    case kFlume:
      return kFlumeKeys;
    case kReservoir:
      return kReservoirKeys;
    case kGate:
      return kGateKeys;
    case kWeir:
      return kWeirKeys;
    case kTailgate:
      return kTailgateKeys;
    case kObstacle:
      return kObstacleKeys;
    case kPorous:
      return kPorousKeys;
    case kInlet:
      return kInletKeys;
    case kOutlet:
      return kOutletKeys;
    case kJump:
      return kJumpKeys;
    default:
      return {};
  }
}

// The [flume] and [jump] tables (parse_flume.cpp).
void read_flume(const Reader& top, CaseSpec& s);
void read_jump(const Reader& top, CaseSpec& s);

}  // namespace froude::case_detail
