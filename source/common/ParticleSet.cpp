#include "common/ParticleSet.h"

namespace blocksph {

const char* toString(ParticleType t) {
    switch (t) {
        case ParticleType::Fixed:
            return "fixed";
        case ParticleType::Moving:
            return "moving";
        case ParticleType::Floating:
            return "floating";
        case ParticleType::Fluid:
            return "fluid";
    }
    return "unknown";
}

void ParticleSet::resize(std::size_t n) {
    id.resize(n);
    type.resize(n);
    mk.resize(n);
    pos.resize(n);
    vel.resize(n, Vec3f::Zero());
    rhop.resize(n);
    mass.resize(n);
    normalGeometric.resize(n, Vec3f::Zero());
    normalEstimated.resize(n, Vec3f::Zero());
    surfaceOffset.resize(n, 0.0f);
}

void ParticleSet::reserve(std::size_t n) {
    id.reserve(n);
    type.reserve(n);
    mk.reserve(n);
    pos.reserve(n);
    vel.reserve(n);
    rhop.reserve(n);
    mass.reserve(n);
    normalGeometric.reserve(n);
    normalEstimated.reserve(n);
    surfaceOffset.reserve(n);
}

}  // namespace blocksph
