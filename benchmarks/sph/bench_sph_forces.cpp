// Times the cell-list build (sort + bins) and one force evaluation on the 2D dam-break particle
// set of the speed bar: a 1 m x 2 m water column in a 4 m tank, Wendland, coefh 1,
// artificial viscosity 0.02, Fourtakas density diffusion 0.1, DBC. Prints ns per particle per
// evaluation for 1 and 2 threads. Usage: bench_sph_forces [repeats] [dp ...]
// BLOCKSPH_BENCH_DIM=3 runs the same case extruded over a 0.2 m wide tank (3D, walls on all four
// sides), to check the 3D path (not part of the speed bar).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "sph/CellList.h"
#include "sph/Forces.h"

using namespace blocksph;
using namespace blocksph::sph;

namespace {

constexpr double kTankLength = 4.0, kTankHeight = 2.5;
constexpr double kColumnWidth = 1.0, kColumnHeight = 2.0;
constexpr double kGravity = 9.81, kRho0 = 1000, kCoefSound = 20;
constexpr double kTankWidth3D = 0.2;  // m, along y (3D variant only)

// Particles straight on the lattice: one boundary layer (bottom and both side walls, like a
// DualSPHysics drawbox face), the column with hydrostatic density. A small jitter of positions
// and velocities keeps the pair loop from seeing a perfect lattice at rest.
FluidState damBreak(int dim, double dp, const TaitEos& eos) {
    FluidState s;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    auto add = [&](double x, double y, double z, ParticleType type, double rho, double jitter) {
        const bool fluid = type == ParticleType::Fluid;
        s.posX.push_back(x + jitter * dp * u(rng));
        s.posY.push_back(dim == 3 ? y + jitter * dp * u(rng) : 0.0);
        s.posZ.push_back(z + jitter * dp * u(rng));
        s.velX.push_back(fluid ? float(0.1 * u(rng)) : 0.0f);
        s.velY.push_back(fluid && dim == 3 ? float(0.1 * u(rng)) : 0.0f);
        s.velZ.push_back(fluid ? float(0.1 * u(rng)) : 0.0f);
        s.rhop.push_back(float(rho));
        s.mass.push_back(float(kRho0 * std::pow(dp, dim)));
        s.type.push_back(type);
        s.id.push_back(std::uint32_t(s.id.size()));
    };
    const int nx = int(std::lround(kTankLength / dp)), nz = int(std::lround(kTankHeight / dp));
    const int ny = dim == 3 ? int(std::lround(kTankWidth3D / dp)) : 0;
    // Boundary: the bottom and the side walls (x walls; in 3D also the y walls).
    for (int j = 0; j <= ny; ++j) {
        for (int k = 0; k <= nz; ++k) {
            for (int i = 0; i <= nx; ++i) {
                const bool wall = k == 0 || i == 0 || i == nx || (dim == 3 && (j == 0 || j == ny));
                if (wall) {
                    add(i * dp, j * dp, k * dp, ParticleType::Fixed, kRho0, 0);
                }
            }
        }
    }
    s.nBound = s.size();
    const int cx = int(std::lround(kColumnWidth / dp)), cz = int(std::lround(kColumnHeight / dp));
    const int cyFirst = dim == 3 ? 1 : 0, cyLast = dim == 3 ? ny - 1 : 0;
    for (int k = 1; k <= cz; ++k) {
        for (int j = cyFirst; j <= cyLast; ++j) {
            for (int i = 1; i <= cx; ++i) {
                const double depth = kColumnHeight + 0.5 * dp - k * dp;
                add(i * dp, j * dp, k * dp, ParticleType::Fluid,
                    eos.hydrostaticDensity(depth, kGravity), 0.05);
            }
        }
    }
    return s;
}

double seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

}  // namespace

int main(int argc, char** argv) {
    const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
    std::vector<double> dps;
    for (int i = 2; i < argc; ++i) {
        dps.push_back(std::atof(argv[i]));
    }
    const char* dimText = std::getenv("BLOCKSPH_BENCH_DIM");
    const int dim = dimText && std::atoi(dimText) == 3 ? 3 : 2;
    if (dps.empty() && dim == 2) {
        dps = {0.01, 0.005, 0.0025};  // about 20k, 80k, 320k fluid particles
    } else if (dps.empty()) {
        dps = {0.02, 0.0125};  // about 50k, 240k fluid particles
    }
    // BLOCKSPH_BENCH_THREADS=N runs N threads only (default: 1 then 2).
    std::vector<int> threadCounts{1, 2};
    if (const char* t = std::getenv("BLOCKSPH_BENCH_THREADS")) {
        threadCounts = {std::max(1, std::atoi(t))};
    }
    std::printf(
        "%dD dam break: Wendland, coefh 1, artificial 0.02, Fourtakas 0.1, DBC; "
        "best of %d evaluations\n",
        dim, repeats);
    std::printf(
        "| dp [m] | particles | threads | sort+bins [ns/p] | forces [ns/p] | total [ns/p] "
        "|\n|---|---|---|---|---|---|\n");
    for (double dp : dps) {
        ForceParams p;
        p.dim = dim;
        p.dp = dp;
        p.h = smoothingLengthFromCoefh(dim, dp, 1.0);
        p.eos = TaitEos::fromSoundSpeed(kCoefSound * std::sqrt(kGravity * kColumnHeight), kRho0);
        p.viscosity = ViscosityKind::Artificial;
        p.viscoValue = 0.02;
        p.densityDiffusion = DensityDiffusion::Fourtakas;
        p.ddtValue = 0.1;
        p.gravityZ = -kGravity;
        const FluidState initial = damBreak(dim, dp, p.eos);
        for (int threads : threadCounts) {
            omp_set_num_threads(threads);
            FluidState s = initial;
            CellList cells;
            ForceOutput out;
            cells.sortAndBin(s, p.dim, p.h);  // warm-up: first sort, allocations
            computeForces(s, cells, p, out);
            double bestSort = 1e30, bestForce = 1e30, bestTotal = 1e30;
            for (int r = 0; r < repeats; ++r) {
                const double t0 = seconds();
                cells.sortAndBin(s, p.dim, p.h);
                const double t1 = seconds();
                computeForces(s, cells, p, out);
                const double t2 = seconds();
                bestSort = std::min(bestSort, t1 - t0);
                bestForce = std::min(bestForce, t2 - t1);
                bestTotal = std::min(bestTotal, t2 - t0);
            }
            const double n = double(s.size());
            std::printf("| %g | %zu | %d | %.1f | %.1f | %.1f |\n", dp, s.size(), threads,
                        1e9 * bestSort / n, 1e9 * bestForce / n, 1e9 * bestTotal / n);
            std::fflush(stdout);
        }
    }
    return 0;
}
