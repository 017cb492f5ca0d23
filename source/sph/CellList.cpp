#include "sph/CellList.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace blocksph::sph {

namespace {

struct Box {
    double lo[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                    std::numeric_limits<double>::max()};
    double hi[3] = {std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest(),
                    std::numeric_limits<double>::lowest()};
};

Box boundingBox(const FluidState& s, int dim) {
    const std::ptrdiff_t n = std::ptrdiff_t(s.size());
    double loX = std::numeric_limits<double>::max(), loY = loX, loZ = loX;
    double hiX = std::numeric_limits<double>::lowest(), hiY = hiX, hiZ = hiX;
    bool finite = true;
#pragma omp parallel for schedule(static) reduction(min : loX, loY, loZ) \
    reduction(max : hiX, hiY, hiZ) reduction(&& : finite)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const double x = s.posX[i], z = s.posZ[i];
        const double y = dim == 3 ? s.posY[i] : 0.0;
        finite = finite && std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
        loX = std::min(loX, x);
        hiX = std::max(hiX, x);
        loY = std::min(loY, y);
        hiY = std::max(hiY, y);
        loZ = std::min(loZ, z);
        hiZ = std::max(hiZ, z);
    }
    if (!finite) {
        throw std::runtime_error("CellList: a particle position is not finite");
    }
    Box b;
    b.lo[0] = loX, b.lo[1] = loY, b.lo[2] = loZ;
    b.hi[0] = hiX, b.hi[1] = hiY, b.hi[2] = hiZ;
    return b;
}

// Stable counting sort of the particles [first, last) by cell: writes the old indices to
// perm[first..last) in sorted order and the absolute begin offsets to begin (size cells + 1).
void countingSort(const std::vector<std::uint32_t>& cellOf, std::uint32_t first, std::uint32_t last,
                  std::size_t cells, std::vector<std::uint32_t>& begin,
                  std::vector<std::uint32_t>& perm) {
    begin.assign(cells + 1, 0);
    for (std::uint32_t i = first; i < last; ++i) {
        ++begin[cellOf[i] + 1];
    }
    begin[0] = first;
    for (std::size_t c = 0; c < cells; ++c) {
        begin[c + 1] += begin[c];
    }
    // begin[c] is now the start of cell c; use a moving cursor per cell (stable order).
    std::vector<std::uint32_t> cursor(begin.begin(), begin.end() - 1);
    for (std::uint32_t i = first; i < last; ++i) {
        perm[cursor[cellOf[i]]++] = i;
    }
}

}  // namespace

void CellList::computeBins(const FluidState& state, int dim, double h) {
    if (!(h > 0)) {
        throw std::runtime_error("CellList: h must be positive");
    }
    const std::size_t n = state.size();
    grid_.dim = dim;
    grid_.cellSize = 2.0 * h;
    const double inv = 1.0 / grid_.cellSize;
    Box box;
    if (n > 0) {
        box = boundingBox(state, dim);
    } else {
        for (int k = 0; k < 3; ++k) {
            box.lo[k] = box.hi[k] = 0;
        }
    }
    // One halo cell below the lowest particle and at least one above the highest one.
    auto axis = [&](int k, double& origin, int& count) {
        origin = box.lo[k] - grid_.cellSize;
        const double cells = std::floor((box.hi[k] - origin) * inv) + 2.0;
        if (cells > double(kMaxCells)) {
            throw std::runtime_error("CellList: the particle domain is too large for 2h cells");
        }
        count = int(cells);
    };
    axis(0, grid_.originX, grid_.nx);
    axis(2, grid_.originZ, grid_.nz);
    if (dim == 3) {
        axis(1, grid_.originY, grid_.ny);
    } else {
        grid_.originY = 0;
        grid_.ny = 1;
    }
    const double total = double(grid_.nx) * grid_.ny * grid_.nz;
    if (total > double(kMaxCells)) {
        throw std::runtime_error("CellList: the particle domain needs more than 2^31 cells of 2h");
    }
    const std::size_t cells = grid_.cellCount();

    unsortedCell_.resize(n);
    const std::ptrdiff_t nn = std::ptrdiff_t(n);
    const CellGrid g = grid_;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < nn; ++i) {
        // The clamp only catches rounding at the box edges: the halo cells must stay empty.
        auto index = [](double coordinate, double origin, double invSize, int count) {
            const double c = std::floor((coordinate - origin) * invSize);
            return std::size_t(std::clamp(c, 1.0, double(count - 2)));
        };
        const std::size_t ix = index(state.posX[i], g.originX, inv, g.nx);
        const std::size_t iz = index(state.posZ[i], g.originZ, inv, g.nz);
        const std::size_t iy = dim == 3 ? index(state.posY[i], g.originY, inv, g.ny) : 0;
        unsortedCell_[i] = std::uint32_t(ix + g.rowStride() * iy + g.layerStride() * iz);
    }

    permutation_.resize(n);
    countingSort(unsortedCell_, 0, std::uint32_t(state.nBound), cells, beginBound_, permutation_);
    countingSort(unsortedCell_, std::uint32_t(state.nBound), std::uint32_t(n), cells, beginFluid_,
                 permutation_);
    cellOfParticle_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < nn; ++i) {
        cellOfParticle_[i] = unsortedCell_[permutation_[i]];
    }
}

void CellList::sortAndBin(FluidState& state, int dim, double h) {
    computeBins(state, dim, h);
    applyPermutation(permutation_, state);
}

int CellList::neighbourRanges(std::size_t c, const std::vector<std::uint32_t>& begin,
                              IndexRange* out) const {
    const std::ptrdiff_t row = std::ptrdiff_t(grid_.rowStride());
    const std::ptrdiff_t layer = std::ptrdiff_t(grid_.layerStride());
    const int yReach = grid_.dim == 3 ? 1 : 0;
    int count = 0;
    for (int dz = -1; dz <= 1; ++dz) {
        for (int dy = -yReach; dy <= yReach; ++dy) {
            const std::ptrdiff_t first = std::ptrdiff_t(c) + dz * layer + dy * row - 1;
            out[count++] = IndexRange{begin[first], begin[first + 3]};
        }
    }
    return count;
}

}  // namespace blocksph::sph
