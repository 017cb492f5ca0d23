#pragma once
// Boundary particle density (notes §5): the two ways boundary particles of the fluid get rho.
//  * DBC (Crespo et al. 2007, notes §5.1): the boundary integrates the continuity equation over
//    its fluid neighbours (the rate is ForceOutput::arhop from computeForces), clamped rho >= rho0
//    after every update: dbcDensityUpdate.
//  * Modified DBC (the paper's "density of DBPs adjusted based on the average density of
//    neighbouring fluid particles", notes §5.3): rho_b = sum_j m_j W_bj / sum_j V_j W_bj over
//    fluid neighbours j at the boundary particle's position, rho0 where no fluid is within 2h,
//    clamped >= rho0; recomputed before each force evaluation: shepardBoundaryDensity.
#include <cstddef>

#include "sph/CellList.h"
#include "sph/FluidState.h"
#include "sph/Kernel.h"

namespace blocksph::sph {

/// rho_new[i] = max(rho0, rho_start[i] + dt * arhop[i]) for the boundary particles i < count (a
/// time integrator's update of the DBC density, with DualSPHysics's clamp, notes §4 and §5.1).
void dbcDensityUpdate(const float* rhoStart, const float* arhop, double dt, double rho0,
                      std::size_t count, float* rhoNew);

/// Overwrites state.rhop[0, nBound) with the clamped Shepard average of the fluid densities
/// (notes §5.3). `cells` must be the CellList that sorted `state`.
void shepardBoundaryDensity(FluidState& state, const CellList& cells, KernelKind kernel, double h,
                            double rho0);

}  // namespace blocksph::sph
