// Cell list tests: the neighbours found through the cell row ranges equal a brute-force O(N^2)
// search; the sort keeps blocks, is stable, and carries every array along.
#include "sph/CellList.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

namespace blocksph::sph {
namespace {

FluidState randomState(int dim, std::size_t nBound, std::size_t nFluid, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ux(-0.3, 0.7), uy(1.0, 1.25), uz(2.0, 2.4);
    FluidState s;
    s.resize(nBound + nFluid);
    s.nBound = nBound;
    for (std::size_t i = 0; i < s.size(); ++i) {
        s.posX[i] = ux(rng);
        s.posY[i] = dim == 3 ? uy(rng) : 0.0;
        s.posZ[i] = uz(rng);
        s.velX[i] = float(i);  // a per-particle tag to check that arrays follow the sort
        s.rhop[i] = 1000.0f + float(i);
        s.mass[i] = 1.0f;
        s.type[i] = i < nBound ? ParticleType::Fixed : ParticleType::Fluid;
        s.id[i] = std::uint32_t(i);
    }
    return s;
}

void checkAgainstBruteForce(int dim) {
    const double h = 0.02;
    FluidState s = randomState(dim, 400, 2600, 7u + unsigned(dim));
    const FluidState original = s;
    CellList cells;
    cells.sortAndBin(s, dim, h);

    // Sort invariants: blocks kept, arrays permuted together, cells ascending within a block.
    ASSERT_EQ(s.nBound, original.nBound);
    for (std::size_t i = 0; i < s.size(); ++i) {
        const std::uint32_t old = cells.permutation()[i];
        EXPECT_EQ(s.id[i], old);
        EXPECT_EQ(s.posX[i], original.posX[old]);
        EXPECT_EQ(s.velX[i], float(old));
        EXPECT_EQ(s.rhop[i], original.rhop[old]);
        EXPECT_EQ(s.type[i], i < s.nBound ? ParticleType::Fixed : ParticleType::Fluid);
        if (i > 0 && i != s.nBound) {
            EXPECT_LE(cells.cellOfParticle()[i - 1], cells.cellOfParticle()[i]);
            if (cells.cellOfParticle()[i - 1] == cells.cellOfParticle()[i]) {
                EXPECT_LT(s.id[i - 1], s.id[i]) << "counting sort must be stable";
            }
        }
    }

    const double support2 = 4 * h * h;
    auto dist2 = [&](std::size_t a, std::size_t b) {
        const double dx = s.posX[a] - s.posX[b], dy = s.posY[a] - s.posY[b];
        const double dz = s.posZ[a] - s.posZ[b];
        return dx * dx + dy * dy + dz * dz;
    };
    IndexRange ranges[CellList::kMaxRanges];
    std::size_t totalPairs = 0;
    for (std::size_t a = 0; a < s.size(); ++a) {
        std::set<std::size_t> viaCells, brute;
        for (const std::vector<std::uint32_t>* begin : {&cells.beginBound(), &cells.beginFluid()}) {
            const int nr = cells.neighbourRanges(cells.cellOfParticle()[a], *begin, ranges);
            ASSERT_EQ(nr, dim == 3 ? 9 : 3);
            for (int r = 0; r < nr; ++r) {
                for (std::uint32_t j = ranges[r].begin; j < ranges[r].end; ++j) {
                    if (j != a && dist2(a, j) <= support2) {
                        EXPECT_TRUE(viaCells.insert(j).second) << "visited twice";
                    }
                }
            }
        }
        for (std::size_t b = 0; b < s.size(); ++b) {
            if (b != a && dist2(a, b) <= support2) {
                brute.insert(b);
            }
        }
        EXPECT_EQ(viaCells, brute) << "particle " << a;
        totalPairs += brute.size();
    }
    EXPECT_GT(totalPairs, s.size());  // the set is dense enough for the check to mean something
}

TEST(CellList, NeighboursEqualBruteForce2D) {
    checkAgainstBruteForce(2);
}
TEST(CellList, NeighboursEqualBruteForce3D) {
    checkAgainstBruteForce(3);
}

TEST(CellList, SortedStateIsAFixedPoint) {
    FluidState s = randomState(3, 50, 500, 3u);
    CellList cells;
    cells.sortAndBin(s, 3, 0.03);
    cells.sortAndBin(s, 3, 0.03);
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_EQ(cells.permutation()[i], i);
    }
}

TEST(CellList, RejectsNonFinitePositions) {
    FluidState s = randomState(2, 5, 20, 1u);
    s.posX[7] = std::nan("");
    CellList cells;
    EXPECT_THROW(cells.sortAndBin(s, 2, 0.02), std::runtime_error);
}

TEST(CellList, PermutationOfCallerArrays) {
    const std::vector<std::uint32_t> perm{2, 0, 1};
    std::vector<int> v{10, 20, 30};
    applyPermutation(perm, v);
    EXPECT_EQ(v, (std::vector<int>{30, 10, 20}));
}

}  // namespace
}  // namespace blocksph::sph
