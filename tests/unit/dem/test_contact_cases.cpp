// Partners other than a fixed floor (another body, a moving boundary), the normal source, the
// filters (behind a surface, no normal), lever arms and input errors.
#include <gtest/gtest.h>

#include <cmath>

#include "DemTestSupport.h"

namespace blocksph::dem {
namespace {

using test::kDp;

// Block-block: sphere i of body 0 over sphere j of body 1 (normals facing each other, offsets
// dp/2). Each sees the other's virtual surface: equal and opposite Hertz forces, damping with
// the reduced mass M_I M_J / (M_I + M_J) (approaching at v).
TEST(BlockBlock, HertzWithReducedMassAndOppositeForces) {
    test::Scene scene;
    const double overlap = 0.02 * kDp, massI = 0.3, massJ = 0.1, speed = 0.05;
    const Vec3 xi(0, 0, kDp - overlap);
    const int bi = scene.addBody(massI, xi);
    scene.addSphere(bi, xi, -Vec3::UnitZ());
    const int bj = scene.addBody(massJ, Vec3::Zero());
    scene.addSphere(bj, Vec3::Zero(), Vec3::UnitZ());
    scene.setBodyVelocity(bi, Vec3(0, 0, -speed));
    const ContactResult r = test::computeOnce(test::testSetup(DemModel::Modified, false), scene);
    const double k = test::referenceStiffness(0.5);
    const double delta = test::actualOverlap(overlap);
    const double reducedMass = massI * massJ / (massI + massJ);
    const double damping =
        dampingConstant(0.6, k, reducedMass, DampingFormula::ConsistentPiSquared);
    const double speedStored = static_cast<float>(speed);
    const double expected =
        k * std::pow(delta, 1.5) + damping * std::pow(delta, 0.25) * speedStored;
    EXPECT_NEAR(r.normalForce[0].z(), expected, 1e-9 * expected);
    EXPECT_NEAR(r.normalForce[1].z(), -expected, 1e-9 * expected);
    EXPECT_EQ(r.contacts[0], 1);
    EXPECT_EQ(r.contacts[1], 1);
}

// A moving boundary (group 1) sliding under a sphere at rest drags it: kinetic friction along
// the boundary's motion, mu_k |F_n|; the reaction on the moving particle is minus the pair force.
TEST(MovingBoundary, DragsSphereAlongItsMotion) {
    test::Scene scene;
    const double belt = 0.2;
    for (int ix = -3; ix <= 3; ++ix) {
        for (int iy = -3; iy <= 3; ++iy) {
            const std::size_t p = scene.addParticle(
                Vec3(ix * kDp, iy * kDp, 0), ParticleType::Moving, Vec3::UnitZ(), 0.5 * kDp, -1, 1);
            scene.vel[p] = Vec3f(static_cast<float>(belt), 0, 0);
        }
    }
    const Vec3 x(0.4 * kDp, 0.1 * kDp, kDp - 0.01 * kDp);
    const int b = scene.addBody(0.1, x);
    scene.addSphere(b, x);
    const ContactResult r = test::computeOnce(test::testSetup(DemModel::Modified, false), scene);
    const double fn = r.normalForce[0].norm();
    ASSERT_GT(fn, 0);
    EXPECT_NEAR(r.frictionForce[0].x(), 0.4 * fn, 1e-9 * fn);
    EXPECT_NEAR(r.frictionForce[0].y(), 0, 1e-12 * fn);
    Vec3 reaction = Vec3::Zero();
    for (std::size_t p = 0; p + 1 < scene.pos.size(); ++p) {
        reaction += r.particleForce[p].cast<double>();
        if (r.particleForce[p].norm() > 0) {
            EXPECT_EQ(r.particleState[p], ContactState::Kinetic);
        }
    }
    EXPECT_NEAR((reaction + r.normalForce[0] + r.frictionForce[0]).norm(), 0, 1e-5 * fn);
}

// Estimated normals use the offset dp/2, not the stored surface offsets.
TEST(NormalSource, EstimatedUsesHalfDpOffset) {
    test::Scene scene;
    scene.addFloor(3, 3);
    for (float& o : scene.offset) {
        o = static_cast<float>(0.3 * kDp);  // would give no contact with geometric normals
    }
    const double overlap = 0.01 * kDp;
    const Vec3 x(0.2 * kDp, 0, kDp - overlap);
    const int b = scene.addBody(0.1, x);
    scene.addSphere(b, x);
    ContactSetup setup = test::testSetup(DemModel::Modified, false);
    EXPECT_EQ(test::computeOnce(setup, scene).contacts[0], 0);
    setup.normals = NormalSource::Estimated;
    const ContactResult r = test::computeOnce(setup, scene);
    const double expected = test::referenceStiffness(0.5) * std::pow(overlap, 1.5);
    EXPECT_NEAR(r.normalForce[0].z(), expected, 1e-9 * expected);
}

// Filters: a sphere behind the surface gets nothing from the modified model. Particles without
// a normal (opposite faces cancelled: a plate one particle thick) act as spheres: the line of
// centres is the normal and the surface is dp/2 in front of the centre, so they can be met from
// either side and nothing tunnels through them (HardCases.FastImpactOnAOneLayerWallDoesNotTunnel).
TEST(Filters, BehindSurfaceIgnoredZeroNormalActsAsSphere) {
    const double overlap = 0.01 * kDp;
    {
        test::Scene scene;
        scene.addFloor(3, 3);
        const Vec3 below(0.2 * kDp, 0, -(kDp - overlap));
        const int b = scene.addBody(0.1, below);
        scene.addSphere(b, below);
        EXPECT_EQ(test::computeOnce(test::testSetup(DemModel::Modified, false), scene).contacts[0],
                  0);
    }
    for (double side : {1.0, -1.0}) {
        test::Scene scene;
        scene.addFloor(3, 3);
        for (Vec3f& n : scene.normal) {
            n.setZero();
        }
        const Vec3 x(0, 0, side * (kDp - overlap));
        const int b = scene.addBody(0.1, x);
        scene.addSphere(b, x);
        const ContactResult r =
            test::computeOnce(test::testSetup(DemModel::Modified, false), scene);
        EXPECT_EQ(r.contacts[0], 1);
        // Pushed away from the plate on either side, along the line of centres (z).
        EXPECT_GT(side * r.normalForce[0].z(), 0);
        EXPECT_NEAR(r.normalForce[0].x(), 0, 1e-9 * std::abs(r.normalForce[0].z()));
        EXPECT_EQ(test::computeOnce(test::testSetup(DemModel::Original, false), scene).contacts[0],
                  1);
    }
}

// A body never contacts itself; fluid particles are ignored.
TEST(Filters, OwnBodyAndFluidIgnored) {
    for (DemModel model : {DemModel::Modified, DemModel::Original}) {
        test::Scene scene;
        const int b = scene.addBody(0.1, Vec3::Zero());
        scene.addSphere(b, Vec3::Zero(), Vec3::UnitZ());
        scene.addSphere(b, Vec3(0, 0, 0.5 * kDp), Vec3::UnitZ());
        scene.addParticle(Vec3(0, 0, -0.5 * kDp), ParticleType::Fluid, Vec3::UnitZ(), 0.5 * kDp, -1,
                          -1);
        const ContactResult r = test::computeOnce(test::testSetup(model, false), scene);
        EXPECT_EQ(r.contacts[0], 0) << toString(model);
        EXPECT_EQ(r.normalForce[0], Vec3::Zero());
        EXPECT_TRUE(std::isinf(r.dtLimit));
    }
}

// Friction acts at the contact point on the virtual surface, x_i - (dp/2 - delta/2) n: torque
// (dp/2 - delta/2) |F_t| about y for a sphere sliding along x with its centre at the body centre.
TEST(LeverArm, FrictionTorqueAtContactPoint) {
    test::Scene scene;
    scene.addFloor(3, 3);
    const double overlap = 0.01 * kDp;
    const Vec3 x(0.3 * kDp, 0, kDp - overlap);
    const int b = scene.addBody(0.1, x);
    scene.addSphere(b, x);
    scene.setBodyVelocity(b, Vec3(0.5, 0, 0));
    const ContactResult r = test::computeOnce(test::testSetup(DemModel::Modified, false), scene);
    const double ft = r.frictionForce[0].norm();
    ASSERT_GT(ft, 0);
    const double arm = 0.5 * kDp - 0.5 * test::actualOverlap(overlap);
    EXPECT_NEAR(r.frictionTorque[0].y(), arm * ft, 1e-9 * arm * ft);
    EXPECT_NEAR(r.frictionTorque[0].x(), 0, 1e-12 * arm * ft);
    EXPECT_NEAR(r.normalTorque[0].norm(), 0, 1e-12 * arm * ft);
}

TEST(InputErrors, Rejected) {
    test::Scene scene;
    scene.addFloor(2, 2);
    const int b = scene.addBody(0.1, Vec3(0, 0, kDp));
    scene.addSphere(b, Vec3(0, 0, kDp));
    const ParticleView view = scene.view();
    ContactSetup setup = test::testSetup(DemModel::Modified, false);
    auto model = makeContactModel(setup, view, 1);
    ContactResult r;
    EXPECT_THROW(model->compute(view, {}, 1e-5, r), std::invalid_argument);
    EXPECT_THROW(model->compute(view, scene.bodies, 0.0, r), std::invalid_argument);
    ParticleView shorter = view;
    shorter.n -= 1;
    EXPECT_THROW(model->compute(shorter, scene.bodies, 1e-5, r), std::invalid_argument);
    ParticleView noNormals = view;
    noNormals.normalGeometric = nullptr;
    EXPECT_THROW(makeContactModel(setup, noNormals, 1), std::invalid_argument);
    setup.dp = 0;
    EXPECT_THROW(makeContactModel(setup, view, 1), std::invalid_argument);
    setup = test::testSetup(DemModel::Original, false);
    setup.materials.clear();
    EXPECT_THROW(makeContactModel(setup, view, 1), std::invalid_argument);
}

}  // namespace
}  // namespace blocksph::dem
