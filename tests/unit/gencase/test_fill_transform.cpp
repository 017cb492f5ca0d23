// Flood fills and the command matrix (doc/gencase.md "Fills", "Transforms").
#include <gtest/gtest.h>

#include "CaseBuilder.h"

namespace blocksph::gencase {
namespace {

using namespace casedef;
using testing::CaseBuilder;
using testing::countType;

CmdDrawPolygon diamond() {
    // Square rotated 45 degrees, half-diagonal 0.3 around (0.5, 0.5): area 0.18 m^2.
    CmdDrawPolygon p;
    p.points = {Vec3(0.2, 0, 0.5), Vec3(0.5, 0, 0.2), Vec3(0.8, 0, 0.5), Vec3(0.5, 0, 0.8)};
    return p;
}

TEST(GencaseFill, FillBoxVoidFillsAClosedPolygon) {
    // The one-layer outline (face mode) covers the band |s| < dp/2; the fill takes the inside:
    // about (area - perimeter dp / 2) / dp^2 nodes. Tolerance 3%.
    const double dp = 0.01;
    CaseBuilder b(dp, Vec3(0, 0, 0), Vec3(1, 0, 1));
    b.mode(DrawMode::Face).bound(0).add(diamond());
    CmdFillBox fill;
    fill.seed = Vec3(0.5, 0, 0.5);
    fill.point = Vec3(0, -1, 0);
    fill.size = Vec3(1, 2, 1);
    b.fluid(0).add(fill);
    const auto g = b.run();
    const double area = 0.18, perimeter = 4 * 0.3 * std::sqrt(2.0);
    const double expected = (area - perimeter * dp / 2) / (dp * dp);
    EXPECT_NEAR(countType(g.particles, ParticleType::Fluid), expected, 0.03 * expected);
}

TEST(GencaseFill, FillPointStaysInsideTheWalls) {
    // A fillpoint inside a closed face-drawn box fills exactly its interior.
    CaseBuilder b(0.1, Vec3(-0.5, 0, -0.5), Vec3(1.5, 0, 1.5));
    b.bound(0).box(Vec3(0, -1, 0), Vec3(0.6, 2, 0.6), kFaceAll);
    CmdFillPoint fill;
    fill.seed = Vec3(0.3, 0, 0.3);
    b.fluid(0).add(fill);
    EXPECT_EQ(countType(b.run().particles, ParticleType::Fluid), 25u);  // 5 x 5 interior
}

TEST(GencaseFill, FillBoxBoundsTheFill) {
    CaseBuilder b(0.1, Vec3(0, 0, 0), Vec3(1, 0, 1));
    CmdFillBox fill;
    fill.seed = Vec3(0.2, 0, 0.2);
    fill.point = Vec3(0.1, -1, 0.1);
    fill.size = Vec3(0.3, 2, 0.2);
    b.fluid(0).add(fill);
    EXPECT_EQ(b.run().particles.size(), 4u * 3u);
}

TEST(GencaseFill, SeedErrors) {
    auto expectError = [](const CaseBuilder& b, const char* what) {
        try {
            b.run();
            ADD_FAILURE() << "expected InputError: " << what;
        } catch (const InputError& e) {
            EXPECT_EQ(e.where().line, 7) << what;
            EXPECT_EQ(e.element(), "<fillpoint>") << what;
        }
    };
    CaseBuilder occupied(0.1, Vec3(0, 0, 0), Vec3(1, 0, 1));
    occupied.bound(0).box(Vec3(0, -1, 0), Vec3(0.5, 2, 0.5));
    CmdFillPoint f;
    f.seed = Vec3(0.2, 0, 0.2);
    occupied.fluid(0).add(f, 7);
    expectError(occupied, "seed on an occupied node");
    CaseBuilder outside(0.1, Vec3(0, 0, 0), Vec3(1, 0, 1));
    f.seed = Vec3(3, 0, 0.2);
    outside.fluid(0).add(f, 7);
    expectError(outside, "seed outside the domain");
    CaseBuilder mode(0.1, Vec3(0, 0, 0), Vec3(1, 0, 1));
    f.seed = Vec3(0.2, 0, 0.2);
    f.modes = 1u << static_cast<unsigned>(FillMode::Border);
    mode.fluid(0).add(f, 7);
    expectError(mode, "unsupported modefill");
}

TEST(GencaseTransform, MoveThenRotatePlacesTheBoxAboutItsOwnOrigin) {
    // move (0.3, 0, 0.2), rotate 30 deg about -y (x towards +z), box [0, 0.4] x [0, 0.2]:
    // centroid M (0.2, 0.1); particle count ~ (0.4 + dp)(0.2 + dp) / dp^2 (full mode).
    const double dp = 0.005, ang = 30 * 3.14159265358979323846 / 180;
    CaseBuilder b(dp, Vec3(-0.5, 0, -0.5), Vec3(1, 0, 1));
    b.add(CmdMove{Vec3(0.3, 0, 0.2)}).add(CmdRotate{30, Vec3(0, -1, 0)});
    b.fluid(0).box(Vec3(0, -1, 0), Vec3(0.4, 2, 0.2));
    const auto g = b.run();
    Vec3 centroid = Vec3::Zero();
    for (const auto& p : g.particles.pos) {
        centroid += p;
    }
    centroid /= static_cast<double>(g.particles.size());
    const Vec3 local(0.2, 0, 0.1);
    const Vec3 expected(0.3 + local.x() * std::cos(ang) - local.z() * std::sin(ang), 0,
                        0.2 + local.x() * std::sin(ang) + local.z() * std::cos(ang));
    EXPECT_NEAR((centroid - expected).norm(), 0, 0.2 * dp);
    const double area = (0.4 + dp) * (0.2 + dp) / (dp * dp);
    EXPECT_NEAR(g.particles.size(), area, 0.03 * area);
    // Extent along the rotated axes: local x in [-dp/2, 0.4 + dp/2] (tolerance dp).
    const Vec3 ex(std::cos(ang), 0, std::sin(ang)), ez(-std::sin(ang), 0, std::cos(ang));
    double lo = 1e9, hi = -1e9, zlo = 1e9, zhi = -1e9;
    for (const auto& p : g.particles.pos) {
        const Vec3 d = p - Vec3(0.3, 0, 0.2);
        lo = std::min(lo, d.dot(ex));
        hi = std::max(hi, d.dot(ex));
        zlo = std::min(zlo, d.dot(ez));
        zhi = std::max(zhi, d.dot(ez));
    }
    EXPECT_NEAR(lo, 0, dp);
    EXPECT_NEAR(hi, 0.4, dp);
    EXPECT_NEAR(zlo, 0, dp);
    EXPECT_NEAR(zhi, 0.2, dp);
}

TEST(GencaseTransform, RotatedBox3DAndMatrixReset) {
    // Rotate 90 deg about z: box [0, 0.4] x [0, 0.2] x [0, 0.1] becomes x in [-0.2, 0], y in
    // [0, 0.4]: on the lattice exactly the same count as the unrotated box.
    const double dp = 0.05;
    CaseBuilder a(dp, Vec3(-1, -1, -1), Vec3(1, 1, 1));
    a.fluid(0).box(Vec3(0, 0, 0), Vec3(0.4, 0.2, 0.1));
    CaseBuilder b(dp, Vec3(-1, -1, -1), Vec3(1, 1, 1));
    b.add(CmdRotate{90, Vec3(0, 0, 1)}).fluid(0).box(Vec3(0, 0, 0), Vec3(0.4, 0.2, 0.1));
    const auto ga = a.run(), gb = b.run();
    EXPECT_EQ(ga.particles.size(), gb.particles.size());
    double xmax = -1, ymax = -1;
    for (const auto& p : gb.particles.pos) {
        xmax = std::max(xmax, p.x());
        ymax = std::max(ymax, p.y());
    }
    EXPECT_NEAR(xmax, 0, 1e-9);
    EXPECT_NEAR(ymax, 0.4, 1e-9);
    CaseBuilder c(dp, Vec3(-1, -1, -1), Vec3(1, 1, 1));
    c.add(CmdRotate{90, Vec3(0, 0, 1)}).add(CmdScale{Vec3(2, 2, 2)}).add(CmdMatrixReset{});
    c.fluid(0).box(Vec3(0, 0, 0), Vec3(0.4, 0.2, 0.1));
    EXPECT_EQ(c.run().particles.pos, ga.particles.pos);
}

TEST(GencaseTransform, ScaleScalesBoxesAndSpheres) {
    const double dp = 0.05;
    CaseBuilder a(dp, Vec3(-1, -1, -1), Vec3(1, 1, 1));
    a.fluid(0).box(Vec3(0, 0, 0), Vec3(0.4, 0.4, 0.4));
    CaseBuilder b(dp, Vec3(-1, -1, -1), Vec3(1, 1, 1));
    b.add(CmdScale{Vec3(2, 2, 2)}).fluid(0).box(Vec3(0, 0, 0), Vec3(0.2, 0.2, 0.2));
    EXPECT_EQ(a.run().particles.size(), b.run().particles.size());
    CmdDrawSphere s;
    s.radius = 0.3;
    CaseBuilder c(dp, Vec3(-1, -1, -1), Vec3(1, 1, 1));
    c.fluid(0).add(s);
    s.radius = 0.1;
    CaseBuilder d(dp, Vec3(-1, -1, -1), Vec3(1, 1, 1));
    d.add(CmdScale{Vec3(3, 3, 3)}).fluid(0).add(s);
    EXPECT_EQ(c.run().particles.size(), d.run().particles.size());
}

}  // namespace
}  // namespace blocksph::gencase
