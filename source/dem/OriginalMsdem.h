#pragma once
// The original MSDEM of Canelas et al. (2016) exactly as DualSPHysics implements it (notes §8.2),
// quirks included (§8.3): line-of-centres normal, contact radius dp/2 for every particle,
// R* = dp/4, reduced mass M/2 against walls, the pi damping, an unclipped normal force and the
// viscous tangential law with its sign logic; no static friction.
#include <cstdint>
#include <vector>

#include "dem/ContactGrid.h"
#include "dem/ContactLaw.h"
#include "dem/ContactModel.h"

namespace blocksph::dem {

/// DualSPHysics's tangential "elastic" branch (k_n dtForce - g_n) |v_t| / 3.5 (notes §8.2; its
/// code comment reads 2/7 (k_n delta_t - g_n v_t)).
constexpr double kOriginalTangentialDivisor = 3.5;
/// tanh(8 |v_t|) with |v_t| in m/s (notes §8.3.3: dimensional).
constexpr double kOriginalTanhScale = 8.0;
/// nu_DEM = 2.49 (k_n/M*)^0.4 |v_n|^0.2 = 0.2 / (3.21 (M*/k_n)^0.4 |v_n|^-0.2 / 40) (notes §8.2).
constexpr double kOriginalRateCoefficient = 2.49;
/// dt = CFL / nu_DEM with DualSPHysics's CFL number 0.2 (notes §6.3, §8.4).
constexpr double kOriginalCfl = 0.2;
/// Wall reduced mass M* = M_I / 2 (notes §8.2, quirk §8.3.4).
constexpr double kOriginalWallMassFraction = 0.5;

class OriginalMsdem final : public ContactModel {
  public:
    OriginalMsdem(const ContactSetup& setup, const ParticleView& initial, std::size_t bodyCount);
    DemModel model() const override { return DemModel::Original; }
    void compute(const ParticleView& particles, const std::vector<BodyView>& bodies, double dtForce,
                 ContactResult& result) override;

  private:
    /// One pair in contact, force on block sphere i from partner j.
    struct PairForce {
        std::uint32_t i = 0, j = 0;
        Vec3 normal = Vec3::Zero();    ///< F_n n
        Vec3 friction = Vec3::Zero();  ///< F_t t
    };
    /// What one thread found (merged in thread order: with a static schedule that is index order).
    struct ThreadBuffer {
        std::vector<PairForce> pairs;
        double dtLimit = 0;
        double maxOverlap = 0;
    };

    ContactSetup setup_;
    std::size_t bodyCount_ = 0;
    PairLawTable laws_;
    ContactNeighbours neighbours_;
    std::vector<ThreadBuffer> buffers_;
};

}  // namespace blocksph::dem
