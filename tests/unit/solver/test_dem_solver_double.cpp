// The DEM time loop against analytic solutions, with the PlaneContactDouble contact model (an
// analytic floor, linear springs, body-level Coulomb friction) so the loop is tested apart from
// the real contact models (test_dem_solver_models.cpp runs them).
#include <gtest/gtest.h>

#include <cmath>

#include "SolverTestSupport.h"

namespace blocksph::solver {
namespace {

using testing::advanceTo;
using testing::BlockScene;
using testing::kG;
using testing::kPi;
using testing::makeDouble;
using testing::makeScene;

constexpr double kStiffness = 1e6;  // N/m per sphere (2D: per metre of width)

TEST(DemSolverDouble, FreeFlightIsExact) {
    // RigidAlgorithm 0: no contact. Constant gravity: the symplectic update is exact for a
    // parabola (c' = c + dt V + dt^2 g / 2), and rotation about y is uniform.
    BlockScene s;
    s.floor = false;
    s.rigidAlgorithm = 0;
    s.velocity = Vec3(1.0, 0, 2.0);
    s.omega = Vec3(0, 3.0, 0);
    solver::Run run = makeScene(s);
    const Vec3 c0 = run.bodies[0].initialState.center;
    DemSolver solver(run, nullptr);
    const double t = 0.7;
    advanceTo(solver, t);
    const Vec3 expected = c0 + t * s.velocity + 0.5 * t * t * Vec3(0, 0, -kG);
    EXPECT_NEAR(solver.time(), t, 1e-15);
    EXPECT_LT((solver.states()[0].center - expected).norm(), 1e-10);
    EXPECT_NEAR(solver.states()[0].linearVelocity.z(), 2.0 - kG * t, 1e-10);
    EXPECT_NEAR(solver.states()[0].accumulatedAngle.y(), 3.0 * t, 1e-10);
    // The particles follow the body rigidly: a particle's distance to the centre is unchanged.
    const FloatingBody& b = run.bodies[0];
    const double r0 = b.offsets.back().norm();
    EXPECT_NEAR((run.particles.pos[b.begin + b.count - 1] - solver.states()[0].center).norm(), r0,
                1e-12);
}

TEST(DemSolverDouble, StepsEndExactlyOnOutputTimes) {
    BlockScene s;
    s.floor = false;
    s.rigidAlgorithm = 0;
    solver::Run run = makeScene(s);
    DemSolver solver(run, nullptr);
    for (int k = 1; k <= 5; ++k) {
        const double tOut = 0.013 * k;
        advanceTo(solver, tOut);
        EXPECT_EQ(solver.time(), tOut);
    }
}

TEST(DemSolverDouble, BlockRestsOnFloorWithoutDrift) {
    BlockScene s;
    solver::Run run = makeScene(s);
    DemSolver solver(run, makeDouble(run, s, kStiffness));
    const Vec3 c0 = solver.states()[0].center;
    advanceTo(solver, 10.0);
    const rigid::BodyState& st = solver.states()[0];
    EXPECT_LT(std::abs(st.center.x() - c0.x()), 1e-6);
    EXPECT_LT(std::abs(st.accumulatedAngle.y()) * 180 / kPi, 1e-4);
    EXPECT_LT(std::abs(st.center.z() - c0.z()), 1e-5);  // started in equilibrium
    EXPECT_GT(solver.forces()[0].staticContacts, 0);
}

TEST(DemSolverDouble, FrictionHoldsBlockOnSlope) {
    BlockScene s;
    s.slopeDeg = 20;  // tan 20 = 0.364 < mu_s
    s.kfric = 0.5;
    s.sfric = 0.6;
    solver::Run run = makeScene(s);
    DemSolver solver(run, makeDouble(run, s, kStiffness));
    const Vec3 c0 = solver.states()[0].center;
    advanceTo(solver, 10.0);
    EXPECT_LT(std::abs(solver.states()[0].center.x() - c0.x()), 1e-5);
}

TEST(DemSolverDouble, BlockSlidesDownSlopeWithCoulombAcceleration) {
    BlockScene s;
    s.slopeDeg = 30;  // tan 30 = 0.577 > mu
    s.kfric = 0.2;
    solver::Run run = makeScene(s);
    DemSolver solver(run, makeDouble(run, s, kStiffness));
    const double a = s.slopeDeg * kPi / 180;
    const double expected = kG * (std::sin(a) - s.kfric * std::cos(a));
    const Vec3 c0 = solver.states()[0].center;
    const double t = 0.5;
    advanceTo(solver, t);
    const double measured = 2 * (solver.states()[0].center.x() - c0.x()) / (t * t);
    EXPECT_NEAR(measured, expected, 0.01 * expected);
}

TEST(DemSolverDouble, PushBelowStaticFrictionHolds) {
    BlockScene s;
    s.kfric = 0.4;
    s.sfric = 0.5;
    s.force = Vec3(0.9 * 0.5 * s.mass * kG, 0, 0);
    solver::Run run = makeScene(s);
    DemSolver solver(run, makeDouble(run, s, kStiffness));
    const Vec3 c0 = solver.states()[0].center;
    advanceTo(solver, 2.0);
    EXPECT_LT(std::abs(solver.states()[0].center.x() - c0.x()), 1e-6);
}

TEST(DemSolverDouble, PushAboveStaticFrictionAccelerates) {
    BlockScene s;
    s.kfric = 0.4;
    s.sfric = 0.5;
    const double force = 1.5 * 0.5 * s.mass * kG;
    s.force = Vec3(force, 0, 0);
    solver::Run run = makeScene(s);
    DemSolver solver(run, makeDouble(run, s, kStiffness));
    const Vec3 c0 = solver.states()[0].center;
    const double t = 0.5;
    advanceTo(solver, t);
    const double expected = force / s.mass - s.kfric * kG;
    const double measured = 2 * (solver.states()[0].center.x() - c0.x()) / (t * t);
    EXPECT_NEAR(measured, expected, 0.01 * expected);
}

TEST(DemSolverDouble, SlidingBlockStopsAtCoulombDistance) {
    BlockScene s;
    s.kfric = 0.3;
    s.velocity = Vec3(1.0, 0, 0);
    solver::Run run = makeScene(s);
    DemSolver solver(run, makeDouble(run, s, kStiffness));
    const Vec3 c0 = solver.states()[0].center;
    advanceTo(solver, 1.0);  // stops after v / (mu g) = 0.34 s
    const double expected = 1.0 / (2 * s.kfric * kG);
    EXPECT_NEAR(solver.states()[0].center.x() - c0.x(), expected, 0.01 * expected);
    EXPECT_LT(std::abs(solver.states()[0].linearVelocity.x()), 1e-9);
}

/// A single-sphere ball dropped from height onto the floor (no friction).
struct Drop {
    BlockScene scene;
    double height = 0.05;  // m, gap between sphere and floor
    Drop(double e) {
        scene.blockSize = Vec3(0.001, 0, 0.001);  // one lattice node: a single sphere
        scene.mass = 1;
        scene.restitution = e;
        scene.kfric = 0;
    }
};

TEST(DemSolverDouble, BouncingBallConservesEnergyForUnitRestitution) {
    Drop d(1.0);
    solver::Run run = makeScene(d.scene);
    auto model = makeDouble(run, d.scene, kStiffness, false);
    const double floorZ = testing::blockBottom(run) - 0.5 * d.scene.dp - d.height;
    model = std::make_unique<testing::PlaneContactDouble>(floorZ, kStiffness, 1.0, 0, 0, d.scene.dp,
                                                          0.0);
    DemSolver solver(run, std::move(model));
    const auto energy = [&]() {
        const rigid::BodyState& st = solver.states()[0];
        return run.bodies[0].body.kineticEnergy(st) + d.scene.mass * kG * st.center.z();
    };
    const double e0 = energy();
    // Bounce period 2 sqrt(2 h / g) = 0.202 s: after 5 bounces, at the top of the 6th flight.
    advanceTo(solver, 5 * 0.2019 + 0.1);
    EXPECT_EQ(solver.forces()[0].contacts, 0);
    EXPECT_NEAR(energy(), e0, 0.01 * std::abs(d.scene.mass * kG * d.height));
}

TEST(DemSolverDouble, MeasuredRestitutionMatchesInput) {
    for (double e : {0.3, 0.5, 0.8}) {
        // Without gravity (which shifts the spring's equilibrium) the linear spring-dashpot
        // (tension allowed) rebounds at exactly e.
        Drop d(e);
        d.scene.gravityMagnitude = 0;
        d.scene.velocity = Vec3(0, 0, -1.0);
        solver::Run run = makeScene(d.scene);
        const double floorZ = testing::blockBottom(run) - 0.5 * d.scene.dp - d.height;
        run.options.dtFixed.value = 1e-5;  // ~300 steps per contact: resolves the impact
        DemSolver solver(run, std::make_unique<testing::PlaneContactDouble>(
                                  floorZ, kStiffness, e, 0, 0, d.scene.dp, 0.0, true));
        double impact = 0, rebound = 0;
        bool touched = false;
        while (solver.time() < 0.5) {
            solver.step(1.0);
            const double vz = solver.states()[0].linearVelocity.z();
            if (solver.forces()[0].contacts > 0 && !touched) {
                touched = true;
            } else if (!touched) {
                impact = vz;
            } else if (touched && solver.forces()[0].contacts == 0) {
                rebound = vz;
                break;
            }
        }
        const double measured = -rebound / impact;
        ::testing::Test::RecordProperty("restitution_" + std::to_string(e),
                                        std::to_string(measured));
        EXPECT_NEAR(measured, e, 0.01 * e) << "input e = " << e;
    }
}

TEST(DemSolverDouble, FtPauseFreezesBodies) {
    BlockScene s;
    s.floor = false;
    s.rigidAlgorithm = 0;
    s.ftPause = 0.3;
    solver::Run run = makeScene(s);
    DemSolver solver(run, nullptr);
    const Vec3 c0 = solver.states()[0].center;
    advanceTo(solver, 0.3);
    EXPECT_EQ(solver.states()[0].center, c0);
    advanceTo(solver, 0.5);
    EXPECT_NEAR(solver.states()[0].center.z(), c0.z() - 0.5 * kG * 0.2 * 0.2, 1e-10);
}

TEST(DemSolverDouble, DtBelowDtMinIsRaisedAndCounted) {
    BlockScene s;
    solver::Run run = makeScene(s);
    run.options.dtMin.value = 1.0;  // larger than any limit
    run.options.timeOut.value = 10.0;
    DemSolver solver(run, makeDouble(run, s, kStiffness));
    solver.step(0.5);
    EXPECT_GE(solver.dtAdjustedToMin(), 1);
}

TEST(DemSolverDouble, BlockThroughWallIsUnstableAndKeepsLastGoodState) {
    BlockScene s;
    s.velocity = Vec3(0, 0, -3.0);
    s.dtFixed = 0.01;  // 3 cm per step into a soft floor: passes 0.5 dp of overlap
    solver::Run run = makeScene(s);
    DemSolver solver(run, makeDouble(run, s, 1e3, false));
    bool unstable = false;
    rigid::BodyState lastGood;
    try {
        for (int k = 0; k < 100; ++k) {
            lastGood = solver.states()[0];
            solver.step(10.0);
        }
    } catch (const InstabilityError& e) {
        unstable = true;
        EXPECT_NE(std::string(e.what()).find("passed through a wall"), std::string::npos);
    }
    ASSERT_TRUE(unstable);
    EXPECT_EQ(solver.states()[0].center, lastGood.center);
}

TEST(DemSolverDouble, NonFiniteStateIsUnstable) {
    BlockScene s;
    s.floor = false;
    s.rigidAlgorithm = 0;
    s.force = Vec3(std::numeric_limits<double>::infinity(), 0, 0);
    solver::Run run = makeScene(s);
    DemSolver solver(run, nullptr);
    try {
        advanceTo(solver, 1.0);
        FAIL() << "expected InstabilityError";
    } catch (const InstabilityError& e) {
        EXPECT_NE(std::string(e.what()).find("floating mkbound 1"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos);
    }
}

TEST(DemSolverDouble, DisplacementLimitedDt) {
    EXPECT_TRUE(std::isinf(displacementLimitedDt(0, 0, 1e-3)));
    EXPECT_DOUBLE_EQ(displacementLimitedDt(2.0, 0, 1e-3), 5e-4);
    const double dt = displacementLimitedDt(0.0, 9.81, 1e-3);
    EXPECT_NEAR(0.5 * 9.81 * dt * dt, 1e-3, 1e-15);
}

}  // namespace
}  // namespace blocksph::solver
