#include "sph/BoundaryDensity.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace blocksph::sph {

void dbcDensityUpdate(const float* rhoStart, const float* arhop, double dt, double rho0,
                      std::size_t count, float* rhoNew) {
    const float dtf = float(dt), rho0f = float(rho0);
    const std::ptrdiff_t n = std::ptrdiff_t(count);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        rhoNew[i] = std::max(rho0f, rhoStart[i] + dtf * arhop[i]);
    }
}

namespace {

template <int Dim, class Kern>
void shepard(FluidState& s, const CellList& cells, const Kern& kern, float rho0) {
    const std::vector<std::uint32_t>& bBound = cells.beginBound();
    const std::vector<std::uint32_t>& bFluid = cells.beginFluid();
    const std::ptrdiff_t cellCount = std::ptrdiff_t(cells.grid().cellCount());
    const double* px = s.posX.data();
    const double* py = s.posY.data();
    const double* pz = s.posZ.data();
    const float* rho = s.rhop.data();
    const float* mass = s.mass.data();
    float* rhoOut = s.rhop.data();  // boundary entries only; fluid entries are only read
#pragma omp parallel
    {
        IndexRange ranges[CellList::kMaxRanges];
#pragma omp for schedule(dynamic, 64)
        for (std::ptrdiff_t c = 0; c < cellCount; ++c) {
            if (bBound[c] == bBound[c + 1]) {
                continue;
            }
            const int nr = cells.neighbourRanges(std::size_t(c), bFluid, ranges);
            for (std::uint32_t i = bBound[c]; i < bBound[c + 1]; ++i) {
                const double x = px[i], y = py[i], z = pz[i];
                float sumMass = 0, sumVolume = 0;  // sum m_j W, sum V_j W
                for (int r = 0; r < nr; ++r) {
#pragma omp simd reduction(+ : sumMass, sumVolume)
                    for (std::uint32_t j = ranges[r].begin; j < ranges[r].end; ++j) {
                        const float dx = float(x - px[j]);
                        const float dy = Dim == 3 ? float(y - py[j]) : 0.0f;
                        const float dz = float(z - pz[j]);
                        const float w = kern.w(std::sqrt(dx * dx + dy * dy + dz * dz));
                        sumMass += mass[j] * w;
                        sumVolume += mass[j] / rho[j] * w;
                    }
                }
                const float average = sumVolume > 0 ? sumMass / sumVolume : rho0;
                rhoOut[i] = std::max(rho0, average);
            }
        }
    }
}

template <int Dim>
void shepardKernel(FluidState& s, const CellList& cells, KernelKind kernel, double h, float rho0) {
    if (kernel == KernelKind::Wendland) {
        shepard<Dim>(s, cells, WendlandKernel::make(Dim, h), rho0);
    } else {
        shepard<Dim>(s, cells, CubicSplineKernel::make(Dim, h), rho0);
    }
}

}  // namespace

void shepardBoundaryDensity(FluidState& state, const CellList& cells, KernelKind kernel, double h,
                            double rho0) {
    const CellGrid& g = cells.grid();
    if (std::abs(g.cellSize - 2 * h) > 1e-12 * h || cells.cellOfParticle().size() != state.size()) {
        throw std::invalid_argument(
            "shepardBoundaryDensity: the cell list was not built for this state with cell 2h");
    }
    if (g.dim == 2) {
        shepardKernel<2>(state, cells, kernel, h, float(rho0));
    } else {
        shepardKernel<3>(state, cells, kernel, h, float(rho0));
    }
}

}  // namespace blocksph::sph
