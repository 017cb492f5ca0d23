#pragma once
// The dp lattice of a case and the per-node storage gencase draws into (doc/gencase.md
// "Lattice"). Nodes are x = pointref + dp * (i, j, k) for the integer vectors that fall inside
// [pointmin, pointmax] (inclusive, with a round-off tolerance). 2D cases have a single row of
// nodes at y = pointmin.y.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "casedef/CaseDef.h"

namespace blocksph::gencase {

/// Tolerance (in units of dp) used when deciding whether a node lies inside an inclusive range:
/// 1.0 / 0.01 must count 101 nodes, not 100, despite round-off.
constexpr double kLatticeTolerance = 1e-6;

/// Inclusive index range of nodes along the three axes (empty when any lo > hi).
struct IndexBox {
    Eigen::Vector3i lo{0, 0, 0};
    Eigen::Vector3i hi{-1, -1, -1};
    bool empty() const { return (hi.array() < lo.array()).any(); }
};

class Lattice {
  public:
    /// Throws InputError at the <definition> when dp <= 0 or the domain holds no node.
    explicit Lattice(const casedef::GeometryDefinition& def);

    double dp() const { return dp_; }
    bool is2D() const { return is2D_; }
    const Eigen::Vector3i& size() const { return n_; }
    std::size_t nodeCount() const {
        return static_cast<std::size_t>(n_.x()) * n_.y() * static_cast<std::size_t>(n_.z());
    }
    /// Storage order: x fastest, then y, then z.
    std::size_t index(int i, int j, int k) const {
        return static_cast<std::size_t>(i) +
               static_cast<std::size_t>(n_.x()) *
                   (static_cast<std::size_t>(j) + static_cast<std::size_t>(n_.y()) * k);
    }
    Eigen::Vector3i unflatten(std::size_t idx) const;
    /// World position of local node (i, j, k) (0-based inside the domain).
    Vec3 position(int i, int j, int k) const {
        return Vec3(origin_.x() + dp_ * i, is2D_ ? origin_.y() : origin_.y() + dp_ * j,
                    origin_.z() + dp_ * k);
    }
    Vec3 position(std::size_t idx) const {
        const Eigen::Vector3i c = unflatten(idx);
        return position(c.x(), c.y(), c.z());
    }
    /// Local indices of the nodes whose positions lie in [lo, hi] (inclusive, tolerance).
    IndexBox nodesIn(const Vec3& lo, const Vec3& hi) const;
    /// Local index of the node nearest to p, or false when p is outside the domain by more than
    /// half a spacing.
    bool nearestNode(const Vec3& p, Eigen::Vector3i& ijk) const;
    bool contains(const Eigen::Vector3i& ijk) const {
        return (ijk.array() >= 0).all() && (ijk.array() < n_.array()).all();
    }

  private:
    double dp_ = 0;
    bool is2D_ = false;
    Vec3 origin_ = Vec3::Zero();  ///< position of local node (0, 0, 0)
    Eigen::Vector3i n_{0, 0, 0};
};

/// What occupies each node: 0 = empty, otherwise the global mk (fluid: 1..fluidcount, boundary:
/// fluidcount+2..). One 16-bit code per node keeps 10 million nodes at 20 MB.
using NodeCode = std::uint16_t;
constexpr NodeCode kEmptyNode = 0;

/// Which drawn shape created each boundary node (0 = none), stored sparsely in chunks that are
/// allocated only where boundary shapes draw: fluid-only regions cost nothing.
class ShapeIdMap {
  public:
    static constexpr std::size_t kChunk = 4096;
    explicit ShapeIdMap(std::size_t nodes) : chunks_((nodes + kChunk - 1) / kChunk) {}
    /// Allocates the chunks covering [first, last]; call before writing in parallel.
    void reserveRange(std::size_t first, std::size_t last);
    std::uint32_t get(std::size_t idx) const {
        const auto& c = chunks_[idx / kChunk];
        return c ? c[idx % kChunk] : 0u;
    }
    /// Only for nodes whose chunk exists or value 0 (a zero write to a missing chunk is a no-op).
    void set(std::size_t idx, std::uint32_t shape) {
        auto& c = chunks_[idx / kChunk];
        if (c) {
            c[idx % kChunk] = shape;
        }
    }

  private:
    std::vector<std::unique_ptr<std::uint32_t[]>> chunks_;
};

}  // namespace blocksph::gencase
