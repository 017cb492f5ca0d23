// Geometric and estimated boundary normals (doc/gencase.md "Normals", "Orientation").
#include <gtest/gtest.h>

#include "CaseBuilder.h"
#include "gencase/Normals.h"

namespace blocksph::gencase {
namespace {

using namespace casedef;
using testing::angleDeg;
using testing::CaseBuilder;

/// Estimated-normal radius used by the pipeline: 2h with h = sqrt(d) dp (coefh 1).
NormalEstimateParams params(double dp, bool is2D) {
    return NormalEstimateParams{dp, 2 * std::sqrt(is2D ? 2.0 : 3.0) * dp, is2D};
}

Vec3 geo(const ParticleSet& p, std::size_t i) {
    return p.normalGeometric[i].cast<double>();
}
Vec3 est(const ParticleSet& p, std::size_t i) {
    return p.normalEstimated[i].cast<double>();
}

TEST(GencaseNormals, FlatWallMultiAndOneLayer) {
    // A 4-layer solid slab (top at z = 0) and a one-layer floor (face-listed box, bottom only):
    // geometric normal (0, 0, 1) exactly; estimated within 0.5 deg away from the slab ends.
    const double dp = 0.01;
    for (bool oneLayer : {false, true}) {
        CaseBuilder b(dp, Vec3(-0.1, 0, -0.1), Vec3(1.1, 0, 0.5));
        if (oneLayer) {
            b.bound(0).box(Vec3(0, -1, 0), Vec3(1, 2, 0.5), kFaceBottom, NormalSide::Inward);
        } else {
            b.bound(0).box(Vec3(0, -1, -0.03), Vec3(1, 2, 0.03));
        }
        auto g = b.run();
        estimateNormals(g.particles, params(dp, true));
        int checked = 0;
        for (std::size_t i = 0; i < g.particles.size(); ++i) {
            const Vec3& p = g.particles.pos[i];
            if (std::abs(p.z()) > 1e-9 || p.x() < 0.1 || p.x() > 0.9) {
                continue;
            }
            EXPECT_LT(angleDeg(geo(g.particles, i), Vec3(0, 0, 1)), 1e-6);
            EXPECT_LT(angleDeg(est(g.particles, i), Vec3(0, 0, 1)), 0.5) << p.transpose();
            ++checked;
        }
        EXPECT_GT(checked, 70) << oneLayer;
    }
}

TEST(GencaseNormals, CircleOfRadius20dp) {
    // Ring (face mode, Outward) and solid disc: geometric within 0.5 deg of the radial direction
    // on the surface nodes (|r - R| < dp / 2). Estimated (radius 2h = 2.83 dp): the staircase of
    // a lattice circle has flat runs of up to 9 nodes that a 2.83 dp neighbourhood sees as flat,
    // so single nodes deviate by up to ~16 deg (measured), 5.6 (ring) and 6.2 (disc) on average;
    // bounds 18 and 7.5 deg
    // and no normal points inward (doc/gencase.md "Estimated normals").
    const double dp = 0.01, r = 20 * dp;
    for (DrawMode mode : {DrawMode::Face, DrawMode::Full}) {
        CaseBuilder b(dp, Vec3(-0.3, 0, -0.3), Vec3(0.3, 0, 0.3));
        CmdDrawCylinder cyl;
        cyl.radius = r;
        cyl.p1 = Vec3(0, -1, 0);
        cyl.p2 = Vec3(0, 1, 0);
        cyl.normals = NormalSide::Outward;
        b.mode(mode).bound(0).add(cyl);
        auto g = b.run();
        estimateNormals(g.particles, params(dp, true));
        int checked = 0;
        double sum = 0;
        for (std::size_t i = 0; i < g.particles.size(); ++i) {
            const Vec3& p = g.particles.pos[i];
            if (std::abs(p.norm() - r) >= dp / 2) {
                continue;
            }
            EXPECT_LT(angleDeg(geo(g.particles, i), p), 0.5);
            const double e = angleDeg(est(g.particles, i), p);
            EXPECT_LT(e, 18.0) << toString(mode) << p.transpose();
            sum += e;
            ++checked;
        }
        ASSERT_GT(checked, 100);
        EXPECT_LT(sum / checked, 7.5) << toString(mode);
    }
}

TEST(GencaseNormals, ConvexCornersGiveTheBisector) {
    const double dp = 0.1;
    CaseBuilder b3(dp, Vec3(-1, -1, -1), Vec3(1, 1, 1));
    b3.bound(0).box(Vec3(0, 0, 0), Vec3(0.5, 0.5, 0.5));
    const auto g3 = b3.run();
    ASSERT_EQ(g3.particles.pos[0], Vec3(0, 0, 0));  // the lo corner comes first (lattice order)
    EXPECT_LT(angleDeg(geo(g3.particles, 0), Vec3(-1, -1, -1)), 1e-4);
    // Edge node (0.2, 0, 0): bisector of y- and z-.
    for (std::size_t i = 0; i < g3.particles.size(); ++i) {
        if ((g3.particles.pos[i] - Vec3(0.2, 0, 0)).norm() < 1e-9) {
            EXPECT_LT(angleDeg(geo(g3.particles, i), Vec3(0, -1, -1)), 1e-4);
        }
    }
    CaseBuilder b2(dp, Vec3(-1, 0, -1), Vec3(1, 0, 1));
    b2.bound(0).box(Vec3(0, -1, 0), Vec3(0.5, 2, 0.5));
    const auto g2 = b2.run();
    EXPECT_LT(angleDeg(geo(g2.particles, 0), Vec3(-1, 0, -1)), 1e-4);
}

TEST(GencaseNormals, ConcaveCornerOfFloorAndWallOfTheSameMk) {
    // Floor z in [-0.05, 0], x in [-0.05, 1]; wall x in [-0.05, 0], z in [0, 0.5], both mk 0.
    // The inner corner node (0, 0) gets the bisector (1, 0, 1)/sqrt 2 within 1 deg; the floor
    // and the wall away from the corner keep (0, 0, 1) and (1, 0, 0).
    const double dp = 0.01;
    CaseBuilder b(dp, Vec3(-0.1, 0, -0.1), Vec3(1.1, 0, 0.6));
    b.bound(0).box(Vec3(-0.05, -1, -0.05), Vec3(1.05, 2, 0.05));
    b.box(Vec3(-0.05, -1, 0), Vec3(0.05, 2, 0.5));
    const auto g = b.run();
    int found = 0;
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        const Vec3& p = g.particles.pos[i];
        if (p.norm() < 1e-9) {
            EXPECT_LT(angleDeg(geo(g.particles, i), Vec3(1, 0, 1)), 1.0);
            ++found;
        } else if (std::abs(p.z()) < 1e-9 && p.x() > 0.05 && p.x() < 0.9) {
            EXPECT_LT(angleDeg(geo(g.particles, i), Vec3(0, 0, 1)), 1e-4);
        } else if (std::abs(p.x()) < 1e-9 && p.z() > 0.05 && p.z() < 0.45) {
            EXPECT_LT(angleDeg(geo(g.particles, i), Vec3(1, 0, 0)), 1e-4) << p.transpose();
        }
    }
    EXPECT_EQ(found, 1);
}

TEST(GencaseNormals, EstimatedAgreesWithGeometricOnA2DSlope) {
    // Solid triangle with a 1:3 slope; surface nodes more than 4 dp from the vertices: estimated
    // (radius 2h) within 5 deg of geometric on average and within 17 deg on every node (the
    // 1:3 staircase repeats every 3 dp, as wide as the neighbourhood; measured maximum 15.4).
    const double dp = 0.01;
    CaseBuilder b(dp, Vec3(-0.1, 0, -0.1), Vec3(1.0, 0, 0.4));
    CmdDrawPolygon poly;
    poly.points = {Vec3(0, 0, 0), Vec3(0.9, 0, 0), Vec3(0.9, 0, 0.3)};
    b.bound(0).add(poly);
    auto g = b.run();
    estimateNormals(g.particles, params(dp, true));
    const Vec3 slopeNormal = Vec3(-0.3, 0, 0.9).normalized();
    int checked = 0, onSlope = 0;
    double sum = 0;
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        const Vec3& p = g.particles.pos[i];
        bool nearVertex = false;
        for (const auto& v : poly.points) {
            nearVertex = nearVertex || (p - v).norm() < 4 * dp;
        }
        // Distance to the three edges (bottom z = 0, right x = 0.9, slope).
        const double dSlope = std::abs(slopeNormal.dot(p));
        const double dist = std::min({std::abs(p.z()), std::abs(p.x() - 0.9), dSlope});
        if (nearVertex || dist >= dp / 2) {
            continue;
        }
        const double e = angleDeg(est(g.particles, i), geo(g.particles, i));
        EXPECT_LT(e, 17.0) << p.transpose();
        sum += e;
        if (dSlope < dp / 2) {
            EXPECT_LT(angleDeg(geo(g.particles, i), slopeNormal), 0.5);
            ++onSlope;
        }
        ++checked;
    }
    EXPECT_GT(onSlope, 50);
    ASSERT_GT(checked, 100);
    EXPECT_LT(sum / checked, 5.0);
}

TEST(GencaseNormals, EstimatedAgreesWithGeometricOn3DBox) {
    const double dp = 0.05;
    CaseBuilder b(dp, Vec3(-0.2, -0.2, -0.2), Vec3(0.8, 0.8, 0.8));
    b.bound(0).box(Vec3(0, 0, 0), Vec3(0.5, 0.5, 0.5));
    auto g = b.run();
    estimateNormals(g.particles, params(dp, false));
    int checked = 0;
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        const Vec3& p = g.particles.pos[i];
        int onFaces = 0, nearEdge = 0;
        for (int a = 0; a < 3; ++a) {
            const double d = std::min(std::abs(p[a]), std::abs(p[a] - 0.5));
            onFaces += d < 1e-9;
            nearEdge += d < 3 * dp - 1e-9;
        }
        if (onFaces != 1 || nearEdge != 1) {
            continue;  // interior, or within 3 dp of an edge
        }
        EXPECT_LT(angleDeg(est(g.particles, i), geo(g.particles, i)), 5.0) << p.transpose();
        ++checked;
    }
    EXPECT_EQ(checked, 6 * 5 * 5);  // 5 x 5 central nodes per face
}

TEST(GencaseNormals, SeparateBodiesDoNotMix) {
    // A floating block resting one dp above the floor: its bottom normals still point down.
    const double dp = 0.01;
    CaseBuilder b(dp, Vec3(-0.1, 0, -0.1), Vec3(1.1, 0, 0.5));
    b.bound(0).box(Vec3(0, -1, -0.03), Vec3(1, 2, 0.03));
    b.bound(5).box(Vec3(0.3, -1, 0.01), Vec3(0.2, 2, 0.1));
    FloatingDef f;
    f.mkbound = 5;
    b.c.floatings.push_back(f);
    auto g = b.run();
    estimateNormals(g.particles, params(dp, true));
    int checked = 0;
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        const Vec3& p = g.particles.pos[i];
        if (g.particles.type[i] == ParticleType::Floating && std::abs(p.z() - 0.01) < 1e-9 &&
            p.x() > 0.35 && p.x() < 0.45) {
            EXPECT_LT(angleDeg(est(g.particles, i), Vec3(0, 0, -1)), 0.5);
            ++checked;
        }
    }
    EXPECT_GT(checked, 5);
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        if (g.particles.type[i] == ParticleType::Fluid) {
            EXPECT_EQ(g.particles.normalEstimated[i], Vec3f::Zero());
        }
    }
}

TEST(GencaseOrientation, DamBreakTankPointsIntoTheTank) {
    const double dp = 0.01;
    CaseBuilder b(dp, Vec3(-0.05, 0, -0.05), Vec3(3.3, 0, 1.2));
    b.fluid(0).box(Vec3(0, -1, 0), Vec3(1.2, 2, 0.6));
    b.bound(0).box(Vec3(0, -1, 0), Vec3(3.22, 2, 1.0), kFaceBottom | kFaceLeft | kFaceRight);
    const auto g = b.run();
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        if (g.particles.type[i] != ParticleType::Fixed) {
            continue;
        }
        const Vec3& p = g.particles.pos[i];
        const Vec3 n = geo(g.particles, i);
        if (p.norm() < 1e-9) {
            EXPECT_LT(angleDeg(n, Vec3(1, 0, 1)), 1e-4);
        } else if (std::abs(p.z()) < 1e-9 && p.x() > 0.005 && p.x() < 3.215) {
            EXPECT_LT(angleDeg(n, Vec3(0, 0, 1)), 1e-4) << p.transpose();
        } else if (std::abs(p.x()) < 1e-9 && p.z() > 0.005) {
            EXPECT_LT(angleDeg(n, Vec3(1, 0, 0)), 1e-4);
        } else if (std::abs(p.x() - 3.22) < 1e-9 && p.z() > 0.005) {
            EXPECT_LT(angleDeg(n, Vec3(-1, 0, 0)), 1e-4);
        }
    }
}

TEST(GencaseOrientation, EmptyTankAndVoidBuildingIn3D) {
    // The CaseDambreak layout, coarse: tank faces (no fluid: the container default points in),
    // the floor under the building carved with setmkvoid, the building drawn with faces top,
    // sides: its inside is void, its normals point out.
    const double dp = 0.05;
    CaseBuilder b(dp, Vec3(-0.1, -0.1, -0.1), Vec3(1.7, 0.8, 0.6));
    b.bound(0).box(Vec3(0, 0, 0), Vec3(1.6, 0.7, 0.4),
                   kFaceBottom | kFaceLeft | kFaceRight | kFaceFront | kFaceBack);
    b.add(CmdSetMkVoid{}).box(Vec3(0.9, 0.25, 0), Vec3(0.15, 0.15, 0.45));
    b.bound(1).box(Vec3(0.9, 0.25, 0), Vec3(0.15, 0.15, 0.45),
                   kFaceTop | kFaceLeft | kFaceRight | kFaceFront | kFaceBack);
    const auto g = b.run();
    int tank = 0, building = 0;
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        const Vec3& p = g.particles.pos[i];
        const Vec3 n = geo(g.particles, i);
        if (g.particles.mk[i] == 11 && std::abs(p.z()) < 1e-9 && p.x() > 0.2 && p.x() < 0.7 &&
            p.y() > 0.02 && p.y() < 0.68) {
            EXPECT_LT(angleDeg(n, Vec3(0, 0, 1)), 1e-4);  // tank floor: up, into the tank
            ++tank;
        }
        if (g.particles.mk[i] == 12 && std::abs(p.z() - 0.45) < 1e-9 && p.x() > 0.92 &&
            p.x() < 1.03 && p.y() > 0.27 && p.y() < 0.38) {
            EXPECT_LT(angleDeg(n, Vec3(0, 0, 1)), 1e-4);  // building roof: up, out of it
            ++building;
        }
        if (g.particles.mk[i] == 12 && std::abs(p.x() - 1.05) < 1e-9 && p.z() > 0.1 &&
            p.z() < 0.35 && p.y() > 0.27 && p.y() < 0.38) {
            EXPECT_LT(angleDeg(n, Vec3(1, 0, 0)), 1e-4);  // right wall: +x, out of it
            ++building;
        }
    }
    EXPECT_GT(tank, 20);
    EXPECT_GT(building, 4);
}

TEST(GencaseOrientation, NormalSideFromTheCommand) {
    const double dp = 0.1;
    for (auto [side, expected] :
         {std::pair{NormalSide::Outward, -1.0}, std::pair{NormalSide::Inward, 1.0}}) {
        CaseBuilder b(dp, Vec3(-0.5, 0, -0.5), Vec3(1.5, 0, 1.5));
        b.bound(0).box(Vec3(0, -1, 0), Vec3(1, 2, 1), kFaceBottom, side);
        const auto g = b.run();
        EXPECT_NEAR(geo(g.particles, 5).z(), expected, 1e-6) << toString(side);
    }
}

}  // namespace
}  // namespace blocksph::gencase

namespace blocksph::gencase {
namespace {

using namespace casedef;
using testing::angleDeg;
using testing::CaseBuilder;

CmdDrawCylinder disc2D(double radius) {
    CmdDrawCylinder cyl;
    cyl.radius = radius;
    cyl.p1 = Vec3(0, -1, 0);
    cyl.p2 = Vec3(0, 1, 0);
    return cyl;
}

TEST(GencaseCarvedNormals, RingCarvedFromADiscFacesTheCarvedSpace) {
    // The BallBowl2D pattern: a solid disc of radius R + 2.5 dp carved by a void disc of radius
    // R - dp/2. The inner layer (R <= r < R + dp) must face the centre (the open space), within
    // 2 deg of the exact radial direction; the outer layer faces outwards.
    const double dp = 0.01, R = 0.2;
    CaseBuilder b(dp, Vec3(-0.3, 0, -0.3), Vec3(0.3, 0, 0.3));
    b.mode(DrawMode::Full).bound(0).add(disc2D(R + 2.5 * dp));
    b.add(CmdSetMkVoid{}).add(disc2D(R - 0.5 * dp));
    const auto g = b.run();
    int inner = 0, outer = 0;
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        const Vec3& p = g.particles.pos[i];
        const Vec3 n = g.particles.normalGeometric[i].cast<double>();
        const double r = p.norm();
        ASSERT_GE(r, R - 1e-9);
        if (r < R + dp) {
            EXPECT_LT(angleDeg(n, -p), 2.0) << p.transpose();
            ++inner;
        } else if (r >= R + 2.5 * dp - dp / 2) {
            EXPECT_LT(angleDeg(n, p), 2.0) << p.transpose();
            ++outer;
        }
    }
    EXPECT_GT(inner, 100);
    EXPECT_GT(outer, 100);
}

TEST(GencaseSurfaceOffset, CarvedRingContactSurfaceIsTheCircle) {
    // The inner layer's contact surface x + d n must lie on the circle of radius R exactly
    // (1e-6 m): the carver of radius R - dp/2 removes the nodes closer than R to the centre.
    const double dp = 0.01, R = 0.2;
    CaseBuilder b(dp, Vec3(-0.3, 0, -0.3), Vec3(0.3, 0, 0.3));
    b.mode(DrawMode::Full).bound(0).add(disc2D(R + 2.5 * dp));
    b.add(CmdSetMkVoid{}).add(disc2D(R - 0.5 * dp));
    const auto g = b.run();
    int inner = 0;
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        const Vec3& p = g.particles.pos[i];
        if (p.norm() >= R + dp)
            continue;
        const Vec3 n = g.particles.normalGeometric[i].cast<double>();
        const Vec3 contact = p + double(g.particles.surfaceOffset[i]) * n;
        EXPECT_NEAR(contact.norm(), R, 1e-6) << p.transpose();
        ++inner;
    }
    EXPECT_GT(inner, 100);
}

TEST(GencaseSurfaceOffset, SlopeContactSurfaceIsFlat) {
    // A 1:3 slope drawn as a rotated solid box: the lattice gives a staircase of particles, but
    // their contact points x + d n lie on one plane, the box face moved out by dp/2 (1e-6 m),
    // and on a lattice-aligned floor d = dp/2 exactly.
    const double dp = 0.01;
    const double angle = std::atan(1.0 / 3.0) * 180.0 / 3.14159265358979323846;
    CaseBuilder b(dp, Vec3(-0.1, 0, -0.5), Vec3(1.2, 0, 0.6));
    b.mode(DrawMode::Full).bound(0);
    b.add(CmdRotate{-angle, Vec3(0, 1, 0)});  // about y: +x rises (right-hand rule, -angle)
    b.box(Vec3(0, -1, -0.1), Vec3(1.0, 2, 0.1));
    const auto g = b.run();
    const Vec3 up(-std::sin(angle * 3.14159265358979323846 / 180), 0,
                  std::cos(angle * 3.14159265358979323846 / 180));
    int surface = 0;
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        const Vec3& p = g.particles.pos[i];
        const Vec3 n = g.particles.normalGeometric[i].cast<double>();
        const double along = p.dot(Vec3(up.z(), 0, -up.x()));  // coordinate along the slope
        // The surface layer (offsets are clamped to [0, dp] deeper in the material).
        if (angleDeg(n, up) > 1.0 || along < 0.05 || along > 0.95 || p.dot(up) < -0.5 * dp) {
            continue;
        }
        const Vec3 contact = p + double(g.particles.surfaceOffset[i]) * n;
        EXPECT_NEAR(contact.dot(up), 0.5 * dp, 1e-6) << p.transpose();
        ++surface;
    }
    EXPECT_GT(surface, 60);
}

TEST(GencaseCarvedNormals, TankCarvedFromASolidBlock) {
    // Outer solid box carved by a void box: the inner floor faces up and the inner walls face the
    // inside, exactly (lattice-aligned faces); the inner bottom corners (concave) and the inner
    // top edges of the walls (convex: the wall top meets the carved side) give the bisector.
    const double dp = 0.01;
    CaseBuilder b(dp, Vec3(-0.05, 0, -0.05), Vec3(0.65, 0, 0.65));
    b.mode(DrawMode::Full).bound(0).box(Vec3(-0.03, -1, -0.03), Vec3(0.66, 2, 0.63));
    b.add(CmdSetMkVoid{}).box(Vec3(0.01, -1, 0.01), Vec3(0.58, 2, 1.0));
    const auto g = b.run();
    int floor = 0, walls = 0, corners = 0;
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        const Vec3& p = g.particles.pos[i];
        const Vec3 n = g.particles.normalGeometric[i].cast<double>();
        const bool atFloor = std::abs(p.z()) < 1e-9, atLeft = std::abs(p.x()) < 1e-9,
                   atRight = std::abs(p.x() - 0.6) < 1e-9;
        const bool insideX = p.x() > 1e-9 && p.x() < 0.6 - 1e-9;
        if (atFloor && insideX) {
            EXPECT_LT(angleDeg(n, Vec3::UnitZ()), 0.5) << p.transpose();
            ++floor;
        } else if ((atLeft || atRight) && p.z() > 1e-9 && p.z() < 0.6 - 1e-9) {
            EXPECT_LT(angleDeg(n, atLeft ? Vec3::UnitX() : Vec3(-1, 0, 0)), 0.5) << p.transpose();
            ++walls;
        } else if ((atLeft || atRight) && (atFloor || std::abs(p.z() - 0.6) < 1e-9)) {
            // Concave bottom corners and convex top edges of the walls: the bisector.
            const Vec3 expected(atLeft ? 1 : -1, 0, 1);
            EXPECT_LT(angleDeg(n, expected), 1.0) << p.transpose();
            ++corners;
        }
    }
    EXPECT_EQ(floor, 59);
    EXPECT_GT(walls, 100);
    EXPECT_EQ(corners, 4);
}

}  // namespace
}  // namespace blocksph::gencase
