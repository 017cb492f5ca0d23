#include "sph/FluidState.h"

#include <stdexcept>
#include <string>

namespace blocksph::sph {

void SymTensorArrays::assign(std::size_t n, float value) {
    for (std::vector<float>* v : {&xx, &xy, &xz, &yy, &yz, &zz}) {
        v->assign(n, value);
    }
}

void FluidState::resize(std::size_t n) {
    for (std::vector<double>* v : {&posX, &posY, &posZ}) {
        v->resize(n);
    }
    for (std::vector<float>* v : {&velX, &velY, &velZ, &rhop, &mass}) {
        v->resize(n);
    }
    type.resize(n);
    id.resize(n);
}

FluidState makeFluidState(const ParticleSet& particles) {
    FluidState s;
    const std::size_t n = particles.size();
    s.resize(n);
    bool fluidSeen = false;
    for (std::size_t i = 0; i < n; ++i) {
        const bool isFluid = particles.type[i] == ParticleType::Fluid;
        if (!isFluid && fluidSeen) {
            throw std::invalid_argument("makeFluidState: boundary particle " + std::to_string(i) +
                                        " follows a fluid particle (expected fixed, moving, "
                                        "floating, fluid order)");
        }
        fluidSeen = fluidSeen || isFluid;
        s.nBound += isFluid ? 0 : 1;
        s.posX[i] = particles.pos[i].x();
        s.posY[i] = particles.pos[i].y();
        s.posZ[i] = particles.pos[i].z();
        s.velX[i] = particles.vel[i].x();
        s.velY[i] = particles.vel[i].y();
        s.velZ[i] = particles.vel[i].z();
        s.rhop[i] = particles.rhop[i];
        s.mass[i] = particles.mass[i];
        s.type[i] = particles.type[i];
        s.id[i] = particles.id[i];
    }
    return s;
}

void applyPermutation(const std::vector<std::uint32_t>& perm, FluidState& state) {
    std::vector<double> scratchD;
    for (std::vector<double>* v : {&state.posX, &state.posY, &state.posZ}) {
        applyPermutation(perm, *v, scratchD);
    }
    std::vector<float> scratchF;
    for (std::vector<float>* v :
         {&state.velX, &state.velY, &state.velZ, &state.rhop, &state.mass}) {
        applyPermutation(perm, *v, scratchF);
    }
    SymTensorArrays& t = state.spsTauOverRho2;
    for (std::vector<float>* v : {&t.xx, &t.xy, &t.xz, &t.yy, &t.yz, &t.zz}) {
        applyPermutation(perm, *v, scratchF);
    }
    applyPermutation(perm, state.type);
    applyPermutation(perm, state.id);
}

}  // namespace blocksph::sph
