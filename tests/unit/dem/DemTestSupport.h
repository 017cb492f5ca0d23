#pragma once
// Particle scenes for the contact-model tests, built directly on the dp lattice.
#include <cmath>
#include <cstdint>
#include <vector>

#include "dem/ContactLaw.h"
#include "dem/ContactModel.h"

namespace blocksph::dem::test {

constexpr double kDp = 0.01;
constexpr double kGravity = 9.81;

/// One material for every particle: E, nu, e, mu_k, mu_s.
inline Material testMaterial(double restitution = 0.6) {
    Material m;
    m.youngModulus = 2e8;
    m.poissonRatio = 0.2;
    m.restitution = restitution;
    m.kineticFriction = 0.4;
    m.staticFriction = 0.5;
    return m;
}

inline ContactSetup testSetup(DemModel model, bool is2D, double restitution = 0.6) {
    ContactSetup s;
    s.dp = kDp;
    s.is2D = is2D;
    s.model = model;
    s.normals = NormalSource::Geometric;
    s.staticSpeedThreshold = 1e-3;
    s.materials = {testMaterial(restitution)};
    return s;
}

/// k_n of a pair of testMaterial with R* = radiusFactor dp, written out independently of
/// ContactLaw: (4/3) E* sqrt(R*), E* = E / (2 (1 - nu^2)).
inline double referenceStiffness(double radiusFactor) {
    const Material m = testMaterial();
    const double combinedModulus = m.youngModulus / (2 * (1 - m.poissonRatio * m.poissonRatio));
    return 4.0 / 3.0 * combinedModulus * std::sqrt(radiusFactor * kDp);
}

/// The scenes store surface offsets, normals and velocities in float like ParticleSet: dp/2 as a
/// float differs from dp/2 by ~1e-10 m, which shifts the virtual surface by that much.
inline double floatOffset() {
    return static_cast<double>(static_cast<float>(0.5 * kDp));
}
/// The overlap the model sees for a sphere placed at nominal overlap (centre dp - nominal above
/// a lattice-aligned face with float offset dp/2).
inline double actualOverlap(double nominal) {
    return nominal + floatOffset() - 0.5 * kDp;
}
/// A vector as the float arrays store it.
inline Vec3 asStored(const Vec3& v) {
    return v.cast<float>().cast<double>();
}

struct Scene {
    std::vector<Vec3> pos;
    std::vector<Vec3f> vel;
    std::vector<ParticleType> type;
    std::vector<Vec3f> normal;
    std::vector<float> offset;
    std::vector<int> body;
    std::vector<int> group;
    std::vector<std::uint16_t> material;
    std::vector<BodyView> bodies;

    std::size_t addParticle(const Vec3& x, ParticleType t, const Vec3& n, double off, int b,
                            int g) {
        pos.push_back(x);
        vel.push_back(Vec3f::Zero());
        type.push_back(t);
        normal.push_back(n.cast<float>());
        offset.push_back(static_cast<float>(off));
        body.push_back(b);
        group.push_back(g);
        material.push_back(0);
        return pos.size() - 1;
    }
    std::size_t addFixed(const Vec3& x, const Vec3& n, double off = 0.5 * kDp) {
        return addParticle(x, ParticleType::Fixed, n, off, -1, 0);
    }
    /// A flat floor of fixed particles through origin, lattice axes R (1,0,0), R (0,1,0),
    /// normal R (0,0,1), offsets dp/2; ix in [-halfX, halfX], iy in [-halfY, halfY] (0 in 2D).
    void addFloor(int halfX, int halfY, const Mat3& rotation = Mat3::Identity(),
                  const Vec3& origin = Vec3::Zero()) {
        for (int ix = -halfX; ix <= halfX; ++ix) {
            for (int iy = -halfY; iy <= halfY; ++iy) {
                addFixed(origin + rotation * Vec3(ix * kDp, iy * kDp, 0), rotation.col(2));
            }
        }
    }
    /// A body of mass M at centre c; its block spheres are added with addSphere.
    int addBody(double mass, const Vec3& center) {
        BodyView b;
        b.mass = mass;
        b.center = center;
        b.inverseInertiaWorld = Mat3::Identity() / (mass * kDp * kDp);
        bodies.push_back(b);
        return static_cast<int>(bodies.size()) - 1;
    }
    std::size_t addSphere(int b, const Vec3& x, const Vec3& n = Vec3::Zero()) {
        return addParticle(x, ParticleType::Floating, n, 0.5 * kDp, b, -1);
    }
    /// Every sphere of body b gets the rigid velocity V + omega x (x - c).
    void setBodyVelocity(int b, const Vec3& v, const Vec3& omega = Vec3::Zero()) {
        BodyView& bv = bodies[static_cast<std::size_t>(b)];
        bv.linearVelocity = v;
        bv.angularVelocity = omega;
        for (std::size_t k = 0; k < pos.size(); ++k) {
            if (body[k] == b) {
                vel[k] = (v + omega.cross(pos[k] - bv.center)).cast<float>();
            }
        }
    }
    void translateBody(int b, const Vec3& d) {
        bodies[static_cast<std::size_t>(b)].center += d;
        for (std::size_t k = 0; k < pos.size(); ++k) {
            if (body[k] == b) {
                pos[k] += d;
            }
        }
    }
    ParticleView view() const {
        ParticleView v;
        v.n = pos.size();
        v.pos = pos.data();
        v.vel = vel.data();
        v.type = type.data();
        v.normalGeometric = normal.data();
        v.normalEstimated = normal.data();
        v.surfaceOffset = offset.data();
        v.body = body.data();
        v.boundaryGroup = group.data();
        v.material = material.data();
        return v;
    }
};

/// Rotation about y by angle (rad): the 2D (x-z) tilt.
inline Mat3 rotationY(double angle) {
    return Eigen::AngleAxisd(angle, Vec3::UnitY()).toRotationMatrix();
}

/// One compute of a fresh model on the scene.
inline ContactResult computeOnce(const ContactSetup& setup, const Scene& scene,
                                 double dtForce = 1e-5) {
    const ParticleView view = scene.view();
    auto model = makeContactModel(setup, view, scene.bodies.size());
    ContactResult result;
    model->compute(view, scene.bodies, dtForce, result);
    return result;
}

}  // namespace blocksph::dem::test
