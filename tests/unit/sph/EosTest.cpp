#include "sph/Eos.h"

#include <gtest/gtest.h>

namespace blocksph::sph {
namespace {

TEST(TaitEos, ConstantsAndRoundTrip) {
    const TaitEos eos = TaitEos::fromSoundSpeed(30.0, 1000.0, 7.0);
    EXPECT_DOUBLE_EQ(eos.b, 30.0 * 30.0 * 1000.0 / 7.0);
    EXPECT_NEAR(eos.soundSpeed(), 30.0, 1e-12);
    EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
    for (double rho : {990.0, 1000.0, 1003.5, 1050.0}) {
        EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-10 * rho);
    }
    // Small compression: P ~ c0^2 (rho - rho0).
    EXPECT_NEAR(eos.pressure(1000.1), 900.0 * 0.1, 0.01 * 90.0);
}

TEST(TaitEos, HydrostaticDensityGivesHydrostaticPressure) {
    const TaitEos eos = TaitEos::fromSoundSpeed(25.0);
    const double g = 9.81, depth = 0.7;
    EXPECT_NEAR(eos.pressure(eos.hydrostaticDensity(depth, g)), 1000.0 * g * depth, 1e-8);
}

}  // namespace
}  // namespace blocksph::sph
