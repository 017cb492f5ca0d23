#pragma once
// Particle sets for the SPH unit tests: regular dp lattices with fields given as functions.
#include <cmath>
#include <functional>
#include <random>

#include "sph/CellList.h"
#include "sph/FluidState.h"
#include "sph/Forces.h"

namespace blocksph::sph::test {

struct Point {
    double x, y, z;
};
using ScalarField = std::function<double(const Point&)>;
using VectorField = std::function<Point(const Point&)>;

/// Lattice of fluid particles at (i + 0.5) dp, i = 0..n-1 along each axis (ny ignored in 2D),
/// with density rho(x), mass rho dp^dim (so V = m/rho = dp^dim exactly) and velocity v(x).
/// `boundaryLayers` lattice layers below z = 0 become Fixed boundary particles (density rho0).
inline FluidState latticeState(int dim, int nx, int ny, int nz, double dp, const ScalarField& rho,
                               const VectorField& vel, int boundaryLayers = 0, double rho0 = 1000) {
    FluidState s;
    const int nyUsed = dim == 3 ? ny : 1;
    const double volume = std::pow(dp, dim);
    auto add = [&](const Point& p, ParticleType type, double density) {
        const Point v = vel(p);
        s.posX.push_back(p.x), s.posY.push_back(p.y), s.posZ.push_back(p.z);
        s.velX.push_back(float(v.x)), s.velY.push_back(dim == 3 ? float(v.y) : 0.0f);
        s.velZ.push_back(float(v.z));
        s.rhop.push_back(float(density));
        s.mass.push_back(float(density * volume));
        s.type.push_back(type);
        s.id.push_back(std::uint32_t(s.id.size()));
    };
    for (int k = -boundaryLayers; k < 0; ++k) {
        for (int j = 0; j < nyUsed; ++j) {
            for (int i = 0; i < nx; ++i) {
                const Point p{(i + 0.5) * dp, dim == 3 ? (j + 0.5) * dp : 0.0, (k + 0.5) * dp};
                add(p, ParticleType::Fixed, rho0);
            }
        }
    }
    s.nBound = s.size();
    for (int k = 0; k < nz; ++k) {
        for (int j = 0; j < nyUsed; ++j) {
            for (int i = 0; i < nx; ++i) {
                const Point p{(i + 0.5) * dp, dim == 3 ? (j + 0.5) * dp : 0.0, (k + 0.5) * dp};
                add(p, ParticleType::Fluid, rho(p));
            }
        }
    }
    return s;
}

inline Point zeroVelocity(const Point&) {
    return {0, 0, 0};
}

/// True when the particle's whole kernel support (radius 2h, plus one dp) lies inside the fluid
/// lattice [0, n dp) along every used axis.
inline bool interior(const FluidState& s, std::size_t i, int dim, int nx, int ny, int nz, double dp,
                     double h) {
    const double margin = 2 * h + dp;
    auto inside = [&](double c, int n) { return c > margin && c < n * dp - margin; };
    return inside(s.posX[i], nx) && inside(s.posZ[i], nz) && (dim == 2 || inside(s.posY[i], ny));
}

/// Water-like parameters: coefh 1 (h = dp sqrt(dim)), c0 = 20 m/s, rho0 = 1000, gamma 7.
inline ForceParams waterParams(int dim, double dp) {
    ForceParams p;
    p.dim = dim;
    p.dp = dp;
    p.h = std::sqrt(double(dim)) * dp;
    p.eos = TaitEos::fromSoundSpeed(20.0, 1000.0, 7.0);
    p.viscosity = ViscosityKind::Artificial;
    p.viscoValue = 0.0;
    p.densityDiffusion = DensityDiffusion::None;
    return p;
}

}  // namespace blocksph::sph::test
