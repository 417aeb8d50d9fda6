// Variable resolution's set-up (numerics.refinement): the case built twice, at numerics.dx and at
// coarse_ratio x dx, each set cut to its domain (the window, or the rest) and its buffers, the inlet and
// the outlet given to the domain that holds them, two engines coupled (coupled_engine.hpp).
#pragma once
#include <functional>
#include <memory>

#include "froude/case/case.hpp"
#include "froude/engine/engine.hpp"
#include "froude/engine/geometry/builder.hpp"

namespace froude {

using BuildParticles = std::function<geometry::BuiltParticles(const CaseSpec&, double h)>;
using MakeParams = std::function<SphParams<2>(double dx, double h, const WallSet<2>& walls)>;

// `fine` is the case built at numerics.dx with `p_fine` its parameters; `build` and `make_params`
// build and parameterise the coarse one. Throws CaseError naming numerics.refinement's keys for a
// window with no interface inside the domain or no fluid in it, and for an interface within the coupling's
// buffers of an inlet's or outlet's buffer or of a named wall body other than the channel (a gate, weir,
// tailgate, block or porous array: each must lie wholly in one domain).
// The window's ends move to the nearest cell boundary of the coarse lattice there (a fine lattice
// shares them): an interface through a column of particles would remove them as having crossed it,
// and the buffers' innermost columns must stand half a spacing from it. `info` gets the window as built
// and each domain's fluid count.
struct RefinedInfo {
  double x_min = 0.0, x_max = 0.0, dx_coarse = 0.0;
  std::size_t n_fine = 0, n_coarse = 0;
};
std::unique_ptr<EngineBase<2>> build_refined_engine(const CaseSpec& spec, const SphParams<2>& p_fine,
                                                    const EngineOptions& opt, geometry::BuiltParticles fine,
                                                    const BuildParticles& build, const MakeParams& make_params,
                                                    RefinedInfo& info);

}  // namespace froude
