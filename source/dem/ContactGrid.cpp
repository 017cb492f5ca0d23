#include "dem/ContactGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace blocksph::dem {

namespace {
/// 21 bits per axis: +-2^20 cells, i.e. +-1.5 km at dp = 1 mm; the cell coordinate is taken
/// modulo 2^21, so far-away cells can share a key: harmless, the callers test the distance.
constexpr int kBitsPerAxis = 21;
constexpr std::uint64_t kAxisMask = (std::uint64_t{1} << kBitsPerAxis) - 1;
}  // namespace

ContactGrid::ContactGrid(double cellSize, bool is2D)
    : cellSize_(cellSize), inverseCellSize_(1.0 / cellSize), is2D_(is2D) {
    if (!(cellSize > 0) || !std::isfinite(cellSize)) {
        throw std::invalid_argument("ContactGrid: the cell size must be positive and finite");
    }
}

ContactGrid::CellCoord ContactGrid::cellOf(const Vec3& x) const {
    const auto axis = [this](double v) {
        return static_cast<std::int64_t>(std::floor(v * inverseCellSize_));
    };
    return {axis(x.x()), is2D_ ? 0 : axis(x.y()), axis(x.z())};
}

std::uint64_t ContactGrid::key(const CellCoord& c) {
    return (static_cast<std::uint64_t>(c.x) & kAxisMask) |
           ((static_cast<std::uint64_t>(c.y) & kAxisMask) << kBitsPerAxis) |
           ((static_cast<std::uint64_t>(c.z) & kAxisMask) << (2 * kBitsPerAxis));
}

void ContactGrid::bin(const Vec3* pos, const std::vector<std::uint32_t>& indices) {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(indices.size());
    for (std::size_t k = 0; k < indices.size(); ++k) {
        keyed[k] = {key(cellOf(pos[indices[k]])), indices[k]};
    }
    std::sort(keyed.begin(), keyed.end());
    sorted_.resize(keyed.size());
    cells_.clear();
    for (std::size_t k = 0; k < keyed.size(); ++k) {
        sorted_[k] = keyed[k].second;
        Range& range = cells_[keyed[k].first];
        if (range.end == 0) {
            range.begin = static_cast<std::uint32_t>(k);
        }
        range.end = static_cast<std::uint32_t>(k + 1);
    }
}

}  // namespace blocksph::dem

namespace blocksph::dem {

void checkParticleView(const ParticleView& p) {
    if (p.n > 0 && (!p.pos || !p.vel || !p.type || !p.body || !p.boundaryGroup || !p.material)) {
        throw std::invalid_argument(
            "dem: ParticleView lacks an array (pos, vel, type, body, boundaryGroup, material)");
    }
}

ContactNeighbours::ContactNeighbours(const ParticleView& initial, double reach, bool is2D)
    : reach_(reach), particleCount_(initial.n), fixedGrid_(reach, is2D), dynamicGrid_(reach, is2D) {
    checkParticleView(initial);
    std::vector<std::uint32_t> fixed;
    for (std::uint32_t k = 0; k < initial.n; ++k) {
        switch (initial.type[k]) {
            case ParticleType::Fixed:
                fixed.push_back(k);
                break;
            case ParticleType::Moving:
                dynamicBoundaries_.push_back(k);
                break;
            case ParticleType::Floating:
                dynamicBoundaries_.push_back(k);
                if (initial.body[k] >= 0) {
                    blockSpheres_.push_back(k);
                }
                break;
            case ParticleType::Fluid:
                break;  // DEM ignores the fluid (notes §8.2)
        }
    }
    fixedGrid_.bin(initial.pos, fixed);
}

void ContactNeighbours::rebin(const ParticleView& particles) {
    if (particles.n != particleCount_) {
        throw std::invalid_argument("dem: the particle count changed since the model was built");
    }
    checkParticleView(particles);
    dynamicGrid_.bin(particles.pos, dynamicBoundaries_);
}

void checkComputeArguments(std::size_t bodies, std::size_t expectedBodies, double dtForce) {
    if (bodies != expectedBodies) {
        throw std::invalid_argument("dem: body count differs from the one the model was built for");
    }
    if (!(dtForce > 0) || !std::isfinite(dtForce)) {
        throw std::invalid_argument("dem: dtForce must be positive and finite");
    }
}

void resetContactResult(std::size_t n, std::size_t bodyCount, ContactResult& result) {
    for (auto* v : {&result.normalForce, &result.normalTorque, &result.frictionForce,
                    &result.frictionTorque}) {
        v->assign(bodyCount, Vec3::Zero());
    }
    result.contacts.assign(bodyCount, 0);
    result.staticContacts.assign(bodyCount, 0);
    result.particleForce.assign(n, Vec3f::Zero());
    result.particleState.assign(n, ContactState::None);
    result.dtLimit = std::numeric_limits<double>::infinity();
    result.maxOverlapRatio = 0;
}

}  // namespace blocksph::dem
