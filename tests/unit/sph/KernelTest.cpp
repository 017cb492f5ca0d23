// Kernel tests against exact properties: unit integral, partition of unity and zero gradient sum
// on a lattice, F = (1/r) dW/dr against a finite difference of W, compact support.
#include "sph/Kernel.h"

#include <gtest/gtest.h>

#include <cmath>

namespace blocksph::sph {
namespace {

// Sum over the lattice {(i + shift) * spacing} of weight(r), times spacing^dim, for |offsets|
// within 2h; shift 0 puts a node on the centre (the "particle itself").
template <class Kern, class Fn>
double latticeSum(const Kern& k, int dim, double h, double spacing, double shift, Fn weight) {
    const int reach = int(std::ceil(2 * h / spacing)) + 1;
    double sum = 0;
    for (int iz = -reach; iz <= reach; ++iz) {
        for (int iy = (dim == 3 ? -reach : 0); iy <= (dim == 3 ? reach : 0); ++iy) {
            for (int ix = -reach; ix <= reach; ++ix) {
                const double x = (ix + shift) * spacing, z = (iz + shift) * spacing;
                const double y = dim == 3 ? (iy + shift) * spacing : 0.0;
                sum += weight(k, x, y, z);
            }
        }
    }
    return sum * std::pow(spacing, dim);
}

template <class Kern>
void checkNormalisation(int dim) {
    const double h = 0.013;
    const Kern k = Kern::make(dim, h);
    // Fine lattice: h/40 in 2D, h/16 in 3D (the lattice sum of a C2 kernel converges fast).
    const double spacing = dim == 2 ? h / 40 : h / 16;
    const double integral =
        latticeSum(k, dim, h, spacing, 0.5, [](const Kern& kk, double x, double y, double z) {
            return double(kk.w(float(std::sqrt(x * x + y * y + z * z))));
        });
    EXPECT_NEAR(integral, 1.0, 1e-4) << toString(Kern::kind) << " dim " << dim;
}

TEST(Kernel, WendlandIntegratesToOne2D) {
    checkNormalisation<WendlandKernel>(2);
}
TEST(Kernel, WendlandIntegratesToOne3D) {
    checkNormalisation<WendlandKernel>(3);
}
TEST(Kernel, CubicSplineIntegratesToOne2D) {
    checkNormalisation<CubicSplineKernel>(2);
}
TEST(Kernel, CubicSplineIntegratesToOne3D) {
    checkNormalisation<CubicSplineKernel>(3);
}

// On the particle lattice itself (spacing dp, coefh 1: h = dp sqrt(dim)), an interior particle
// has sum_j V_j W_ij close to 1 (quadrature error of the coarse lattice) and sum_j V_j grad W_ij
// exactly 0 by symmetry (float rounding only).
template <class Kern>
void checkParticleLattice(int dim, double unityTolerance) {
    const double dp = 0.01, h = std::sqrt(double(dim)) * dp;
    const Kern k = Kern::make(dim, h);
    const double unity =
        latticeSum(k, dim, h, dp, 0.0, [](const Kern& kk, double x, double y, double z) {
            return double(kk.w(float(std::sqrt(x * x + y * y + z * z))));
        });
    EXPECT_NEAR(unity, 1.0, unityTolerance) << toString(Kern::kind) << " dim " << dim;
    for (int axis = 0; axis < 3; axis += (dim == 3 ? 1 : 2)) {
        auto gradComponent = [axis](const Kern& kk, double x, double y, double z) {
            const double r = std::sqrt(x * x + y * y + z * z);
            const double c = axis == 0 ? x : (axis == 1 ? y : z);
            return double(kk.f(float(r))) * c;
        };
        auto gradMagnitude = [axis, &gradComponent](const Kern& kk, double x, double y, double z) {
            return std::abs(gradComponent(kk, x, y, z));
        };
        const double sum = latticeSum(k, dim, h, dp, 0.0, gradComponent);
        const double scale = latticeSum(k, dim, h, dp, 0.0, gradMagnitude);
        EXPECT_LT(std::abs(sum), 1e-6 * scale) << "axis " << axis;
    }
}

// Tolerances: the lattice quadrature errors at coefh 1 (measured: Wendland 2D +6.3e-3, 3D
// +1.8e-3; cubic spline 2D +2.4e-3, 3D +1.2e-3), rounded up to 1e-2 and 3e-3.
TEST(Kernel, WendlandPartitionOfUnityOnParticleLattice2D) {
    checkParticleLattice<WendlandKernel>(2, 1e-2);
}
TEST(Kernel, WendlandPartitionOfUnityOnParticleLattice3D) {
    checkParticleLattice<WendlandKernel>(3, 3e-3);
}
TEST(Kernel, CubicSplinePartitionOfUnityOnParticleLattice2D) {
    checkParticleLattice<CubicSplineKernel>(2, 3e-3);
}
TEST(Kernel, CubicSplinePartitionOfUnityOnParticleLattice3D) {
    checkParticleLattice<CubicSplineKernel>(3, 3e-3);
}

// F(r) r equals dW/dr by central differences (step 1e-3 h; float rounding of W then limits the
// difference to about 1e-4 of max |dW/dr|, tolerance 1e-3).
template <class Kern>
void checkGradient(int dim) {
    const double h = 0.02;
    const Kern k = Kern::make(dim, h);
    const double step = 1e-3 * h;
    double maxSlope = 0;
    for (int i = 1; i < 200; ++i) {
        const double r = i * 0.01 * h;
        maxSlope = std::max(maxSlope, std::abs(double(k.f(float(r))) * r));
    }
    for (int i = 1; i < 200; ++i) {
        const double r = i * 0.01 * h;
        const double fd =
            (double(k.w(float(r + step))) - double(k.w(float(r - step)))) / (2 * step);
        EXPECT_NEAR(double(k.f(float(r))) * r, fd, 1e-3 * maxSlope)
            << toString(Kern::kind) << " dim " << dim << " q " << r / h;
    }
}

TEST(Kernel, WendlandGradientMatchesFiniteDifference) {
    checkGradient<WendlandKernel>(2);
    checkGradient<WendlandKernel>(3);
}
TEST(Kernel, CubicSplineGradientMatchesFiniteDifference) {
    checkGradient<CubicSplineKernel>(2);
    checkGradient<CubicSplineKernel>(3);
}

TEST(Kernel, ZeroOutsideSupportAndFiniteAtOrigin) {
    const double h = 0.03;
    for (int dim : {2, 3}) {
        const WendlandKernel w = WendlandKernel::make(dim, h);
        const CubicSplineKernel c = CubicSplineKernel::make(dim, h);
        for (double q : {2.0001, 2.5, 3.0, 10.0}) {
            EXPECT_EQ(w.w(float(q * h)), 0.0f);
            EXPECT_EQ(w.f(float(q * h)), 0.0f);
            EXPECT_EQ(c.w(float(q * h)), 0.0f);
            EXPECT_EQ(c.f(float(q * h)), 0.0f);
        }
        // W(0) = alpha_D for both (Wendland: (1)^4 (1); cubic: 1).
        EXPECT_FLOAT_EQ(w.w(0.0f), float(WendlandKernel::normalisation(dim, h)));
        EXPECT_FLOAT_EQ(c.w(0.0f), float(CubicSplineKernel::normalisation(dim, h)));
        EXPECT_TRUE(std::isfinite(w.f(0.0f)));
        EXPECT_TRUE(std::isfinite(c.f(0.0f)));
    }
}

TEST(Kernel, TensileRatioIsOneAtReferenceSpacing) {
    const double h = 0.02;
    const CubicSplineKernel c = CubicSplineKernel::make(2, h);
    EXPECT_NEAR(c.tensileRatio(float(h / 1.5)), 1.0f, 1e-6);
    EXPECT_LT(c.tensileRatio(float(1.5 * h)), 1.0f);
}

TEST(Kernel, SmoothingLength) {
    EXPECT_NEAR(smoothingLengthFromCoefh(3, 0.01, 0.866025), 0.015, 1e-7);  // h = 1.5 dp
    EXPECT_NEAR(smoothingLengthFromCoefh(2, 0.01, 1.0), 0.01 * std::sqrt(2.0), 1e-15);
    EXPECT_DOUBLE_EQ(smoothingLengthFromHdp(0.01, 1.2), 0.012);
}

}  // namespace
}  // namespace blocksph::sph
