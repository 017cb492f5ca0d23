#pragma once
// Boundary surface normals for the modified MSDEM (paper §II.B, Fig. 2).
#include "common/ParticleSet.h"

namespace blocksph::gencase {

struct NormalEstimateParams {
    double dp = 0;
    double radius = 0;  ///< neighbourhood radius, m (default chosen by the caller: 2h)
    bool is2D = false;
};

/// Fills particles.normalEstimated for every boundary particle (fixed, moving, floating) from the
/// positions of its neighbouring boundary particles of the same body (paper Fig. 2): the unit
/// vector pointing away from the material. Fluid particles get zero.
void estimateNormals(ParticleSet& particles, const NormalEstimateParams& params);

}  // namespace blocksph::gencase
