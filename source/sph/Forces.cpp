#include "sph/Forces.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace blocksph::sph {

const char* toString(ViscosityKind v) {
    switch (v) {
        case ViscosityKind::Artificial:
            return "artificial";
        case ViscosityKind::LaminarSps:
            return "laminar+sps";
        case ViscosityKind::Laminar:
            return "laminar";
    }
    return "?";
}
const char* toString(DensityDiffusion d) {
    switch (d) {
        case DensityDiffusion::None:
            return "none";
        case DensityDiffusion::Molteni:
            return "molteni";
        case DensityDiffusion::Fourtakas:
            return "fourtakas";
        case DensityDiffusion::FourtakasFull:
            return "fourtakas-full";
    }
    return "?";
}
const char* toString(PressureForm p) {
    return p == PressureForm::DualSPHysics ? "dualsphysics" : "symmetric";
}
const char* toString(BoundaryDensity b) {
    return b == BoundaryDensity::Dbc ? "dbc" : "shepard-average";
}

double variableTimeStep(const TimeStepMaxima& m, double h, double c0, double cfl) {
    // notes §6.3; a fluid at rest (|a| = 0) is limited by the sound speed alone.
    constexpr double kVelocityFactor = 10;  // max(c0, 10 Vmax)
    const double dtForce = m.aceMax > 0 ? std::sqrt(h / m.aceMax) : HUGE_VAL;
    const double dtCv =
        h / (std::max(c0, kVelocityFactor * m.velMax) + h * std::max(0.0f, m.viscDtMax));
    return cfl * std::min(dtForce, dtCv);
}

namespace {

// Viscosity policies (notes §3.1, §3.2): which terms the pair loop compiles in.
struct ArtificialVisc {
    static constexpr bool kArtificial = true, kLaminar = false, kSps = false;
};
struct LaminarVisc {
    static constexpr bool kArtificial = false, kLaminar = true, kSps = false;
};
struct LaminarSpsVisc {
    static constexpr bool kArtificial = false, kLaminar = true, kSps = true;
};

// SPS constants (notes §3.2, Dalrymple & Rogers 2006).
constexpr double kSmagorinsky = 0.12;  // C_s
constexpr double kBlin = 0.0066;       // C_I

// Neighbour arrays of one block, as raw pointers so the pair loop vectorises.
struct PairArrays {
    const double* px;
    const double* py;
    const double* pz;
    const float* vx;
    const float* vy;
    const float* vz;
    const float* rho;
    const float* mass;
    const float* vol;
    const float* pressTerm;
    const float* rhoFactor;
    const float* tensile;
    const float* txx;
    const float* txy;
    const float* txz;
    const float* tyy;
    const float* tyz;
    const float* tzz;
};

struct PairConstants {
    float kernelSize2 = 0;  // (2h)^2
    float eta2 = 0;
    float artViscCoef = 0;  // -2 alpha c0 h: Pi = coef min(v.r,0) / ((r^2+eta^2)(rho_a+rho_b))
    float laminarCoef = 0;  // 4 nu0
    float ddtgz = 0;        // rho0 |g_z| / B (notes §2.3)
    // rho^H_ba = rho0 ((1+x)^(1/gamma) - 1), x = ddtgz (z_a - z_b), as its Taylor series
    // x (c1 + x (c2 + x c3)); zero unless Fourtakas. The fourth-order remainder is below
    // 2e-7 rho0 x^4, far under float resolution for |x| < 0.1 (x ~ gamma g 2h / c0^2 << 0.1).
    float hydroC1 = 0, hydroC2 = 0, hydroC3 = 0;
};

// The state of the particle a whose sums are being gathered.
struct Centre {
    double x, y, z;
    float vx, vy, vz, rho, pressTerm, rhoFactor, tensile;
    float txx, txy, txz, tyy, tyz, tzz;
};

struct Sums {
    float ax = 0, ay = 0, az = 0;
    float cont = 0;        // sum V_b v_ab.gradW
    float ddt = 0;         // sum V_b (rho^D_a - rho^D_b) r.gradW / (r^2+eta^2)
    float nu = 0;          // max v_ab.r_ab/(r^2+eta^2)
    float neighbours = 0;  // pairs within 2h
    float gxx = 0, gxy = 0, gxz = 0, gyy = 0, gyz = 0, gzz = 0;  // velocity gradient, symmetrised
};

Centre centreOf(const PairArrays& a, std::size_t i, bool sps) {
    Centre c{};
    c.x = a.px[i], c.y = a.py[i], c.z = a.pz[i];
    c.vx = a.vx[i], c.vy = a.vy[i], c.vz = a.vz[i];
    c.rho = a.rho[i], c.pressTerm = a.pressTerm[i], c.rhoFactor = a.rhoFactor[i];
    c.tensile = a.tensile ? a.tensile[i] : 0.0f;
    if (sps) {
        c.txx = a.txx[i], c.txy = a.txy[i], c.txz = a.txz[i];
        c.tyy = a.tyy[i], c.tyz = a.tyz[i], c.tzz = a.tzz[i];
    }
    return c;
}

// Sums over the candidate neighbours [begin, end) of one cell row. Every candidate is evaluated
// and the kernel's clamp zeroes those beyond 2h, so the loop has no branch and vectorises.
template <int Dim, class Kern, class Visc, bool Momentum>
inline __attribute__((always_inline)) void accumulate(const Kern& kern, const PairArrays& arr,
                                                      const PairConstants& k, const Centre& a,
                                                      std::uint32_t begin, std::uint32_t end,
                                                      Sums& s) {
    if (begin == end) {
        return;  // empty rows (most boundary rows): skip the reduction set-up
    }
    // Local restrict copies: the loop's reduction temporaries must not look like aliases of the
    // arrays, or the compiler reloads every pointer per pair and does not vectorise.
    const double* __restrict px = arr.px + begin;
    const double* __restrict py = arr.py + begin;
    const double* __restrict pz = arr.pz + begin;
    const float* __restrict vx = arr.vx + begin;
    const float* __restrict vy = arr.vy + begin;
    const float* __restrict vz = arr.vz + begin;
    const float* __restrict rho = arr.rho + begin;
    const float* __restrict mass = arr.mass + begin;
    const float* __restrict vol = arr.vol + begin;
    const float* __restrict pressTerm = arr.pressTerm + begin;
    const float* __restrict rhoFactor = arr.rhoFactor + begin;
    const float* __restrict tensile = arr.tensile ? arr.tensile + begin : nullptr;
    const float* __restrict ptxx = arr.txx ? arr.txx + begin : nullptr;
    const float* __restrict ptxy = arr.txy ? arr.txy + begin : nullptr;
    const float* __restrict ptxz = arr.txz ? arr.txz + begin : nullptr;
    const float* __restrict ptyy = arr.tyy ? arr.tyy + begin : nullptr;
    const float* __restrict ptyz = arr.tyz ? arr.tyz + begin : nullptr;
    const float* __restrict ptzz = arr.tzz ? arr.tzz + begin : nullptr;
    const Kern kl = kern;
    const PairConstants kc = k;
    float ax = 0, ay = 0, az = 0, cont = 0, ddt = 0, nu = s.nu, nb = 0;
    float gxx = 0, gxy = 0, gxz = 0, gyy = 0, gyz = 0, gzz = 0;
    // Pointers start at `begin` and the count is a signed int: the simplest loop the
    // vectoriser can take (no unsigned wrap-around to version for).
    const int count = int(end - begin);
#pragma omp simd reduction(+ : ax, ay, az, cont, ddt, nb, gxx, gxy, gxz, gyy, gyz, gzz) \
    reduction(max : nu)
    for (int j = 0; j < count; ++j) {
        // Relative position in double, then float (DESIGN.md "Positions in double").
        const float dx = float(a.x - px[j]);
        const float dy = Dim == 3 ? float(a.y - py[j]) : 0.0f;
        const float dz = float(a.z - pz[j]);
        const float r2 = dx * dx + dy * dy + dz * dz;
        const float r = std::sqrt(r2);
        const float fac = kl.f(r);  // 0 beyond 2h
        const float dvx = a.vx - vx[j];
        const float dvy = Dim == 3 ? a.vy - vy[j] : 0.0f;
        const float dvz = a.vz - vz[j];
        const float vr = dvx * dx + dvy * dy + dvz * dz;
        const float invR2 = 1.0f / (r2 + kc.eta2);
        // A select between constants only: selecting between computed values would need
        // -fno-trapping-math for the loop to be if-converted and vectorised.
        const float inside = r2 <= kc.kernelSize2 ? 1.0f : 0.0f;
        nu = std::max(nu, inside * vr * invR2);
        nb += inside;
        const float volB = vol[j];
        // Continuity (notes §2.1): rho_a sum V_b v_ab.gradW; rho_a is applied by the caller.
        cont += volB * fac * vr;
        // Density diffusion (notes §2.2-2.3): (rho_a - rho_b) + rho^H_ba.
        const float x = kc.ddtgz * dz;
        const float rhoH = x * (kc.hydroC1 + x * (kc.hydroC2 + x * kc.hydroC3));
        ddt += volB * (a.rho - rho[j] + rhoH) * fac * r2 * invR2;
        if constexpr (Momentum) {
            // Pressure (notes §3): Xa Yb + Xb Ya gives either form (see Scratch).
            float p = a.pressTerm * rhoFactor[j] + pressTerm[j] * a.rhoFactor;
            if constexpr (Kern::hasTensileCorrection) {
                float f2 = kl.tensileRatio(r);
                f2 *= f2;
                p += f2 * f2 * (a.tensile + tensile[j]);
            }
            if constexpr (Visc::kArtificial) {
                p += kc.artViscCoef * std::min(vr, 0.0f) * invR2 / (a.rho + rho[j]);
            }
            const float mp = mass[j] * p * fac;
            ax -= mp * dx;
            ay -= mp * dy;
            az -= mp * dz;
            if constexpr (Visc::kLaminar) {
                // Lo & Shao (notes §3.2): m_b 4 nu0 r.gradW / ((rho_a+rho_b)(r^2+eta^2)) v_ab.
                const float l = mass[j] * kc.laminarCoef * fac * r2 * invR2 / (a.rho + rho[j]);
                ax += l * dvx;
                ay += l * dvy;
                az += l * dvz;
            }
            if constexpr (Visc::kSps) {
                const float frx = fac * dx, fry = fac * dy, frz = fac * dz;
                const float txx = a.txx + ptxx[j], txz = a.txz + ptxz[j];
                const float tzz = a.tzz + ptzz[j];
                const float mb = mass[j];
                if constexpr (Dim == 3) {
                    const float txy = a.txy + ptxy[j], tyy = a.tyy + ptyy[j];
                    const float tyz = a.tyz + ptyz[j];
                    ax += mb * (txx * frx + txy * fry + txz * frz);
                    ay += mb * (txy * frx + tyy * fry + tyz * frz);
                    az += mb * (txz * frx + tyz * fry + tzz * frz);
                    gxy -= volB * (dvx * fry + dvy * frx);
                    gyy -= volB * dvy * fry;
                    gyz -= volB * (dvy * frz + dvz * fry);
                } else {
                    ax += mb * (txx * frx + txz * frz);
                    az += mb * (txz * frx + tzz * frz);
                }
                // Velocity gradient sum V_b (v_b - v_a) (x) gradW, stored as S_ii and 2 S_ij.
                gxx -= volB * dvx * frx;
                gxz -= volB * (dvx * frz + dvz * frx);
                gzz -= volB * dvz * frz;
            }
        }
    }
    s.ax += ax, s.ay += ay, s.az += az;
    s.cont += cont, s.ddt += ddt, s.nu = nu, s.neighbours += nb;
    s.gxx += gxx, s.gxy += gxy, s.gxz += gxz, s.gyy += gyy, s.gyz += gyz, s.gzz += gzz;
}

struct Setup {
    PairArrays arrays;
    PairConstants fluidNeighbour;     // constants for fluid b
    PairConstants boundNeighbour;     // constants for boundary b (viscosity factor)
    float ddtCoef = 0;                // delta 2h c0 (0: none)
    float ddtBoundWeight = 0;         // 1: boundary neighbours summed in the diffusion
    bool ddtOffNearBoundary = false;  // any boundary neighbour disables the diffusion of a
    float spsSmag = 0, spsBlin = 0;
    bool boundaryPass = false;  // DBC rates or boundary forces wanted
    bool boundaryDbc = false;
};

// New SPS stresses of particle a from its velocity gradient (notes §3.2).
template <int Dim>
void spsStress(const Sums& s, float rho, float smag, float blin, SymTensorArrays& out,
               std::size_t i) {
    const float sxx = s.gxx, syy = Dim == 3 ? s.gyy : 0.0f, szz = s.gzz;
    const float gxy = Dim == 3 ? s.gxy : 0.0f, gyz = Dim == 3 ? s.gyz : 0.0f, gxz = s.gxz;
    const float s2 = 2.0f * (sxx * sxx + syy * syy + szz * szz) + gxy * gxy + gxz * gxz + gyz * gyz;
    const float nuT = smag * std::sqrt(s2);
    const float div = sxx + syy + szz;
    const float invRho = 1.0f / rho;
    const float diag = -nuT * div - blin * s2;
    out.xx[i] = invRho * (2.0f * nuT * sxx + diag);
    out.zz[i] = invRho * (2.0f * nuT * szz + diag);
    out.xz[i] = invRho * nuT * gxz;  // 2 nu' S_xz
    if constexpr (Dim == 3) {
        out.yy[i] = invRho * (2.0f * nuT * syy + diag);
        out.xy[i] = invRho * nuT * gxy;
        out.yz[i] = invRho * nuT * gyz;
    }
}

template <int Dim, class Kern, class Visc>
void interact(const FluidState& state, const CellList& cells, const Kern& kern, const Setup& st,
              ForceOutput& out) {
    const CellGrid& grid = cells.grid();
    const std::ptrdiff_t cellCount = std::ptrdiff_t(grid.cellCount());
    const std::vector<std::uint32_t>& bFluid = cells.beginFluid();
    const std::vector<std::uint32_t>& bBound = cells.beginBound();
    const PairArrays& arr = st.arrays;
    float ace2Max = 0, nuMax = 0;
#pragma omp parallel reduction(max : ace2Max, nuMax)
    {
        IndexRange fluidRanges[CellList::kMaxRanges], boundRanges[CellList::kMaxRanges];
        // Fluid particles: momentum, continuity, diffusion over fluid and boundary neighbours.
#pragma omp for schedule(dynamic, 64) nowait
        for (std::ptrdiff_t c = 0; c < cellCount; ++c) {
            if (bFluid[c] == bFluid[c + 1]) {
                continue;
            }
            const int nr = cells.neighbourRanges(std::size_t(c), bFluid, fluidRanges);
            cells.neighbourRanges(std::size_t(c), bBound, boundRanges);
            for (std::uint32_t i = bFluid[c]; i < bFluid[c + 1]; ++i) {
                const Centre a = centreOf(arr, i, Visc::kSps);
                Sums fs, bs;
                for (int r = 0; r < nr; ++r) {
                    accumulate<Dim, Kern, Visc, true>(kern, arr, st.fluidNeighbour, a,
                                                      fluidRanges[r].begin, fluidRanges[r].end, fs);
                }
                bs.nu = fs.nu;
                for (int r = 0; r < nr; ++r) {
                    accumulate<Dim, Kern, Visc, true>(kern, arr, st.boundNeighbour, a,
                                                      boundRanges[r].begin, boundRanges[r].end, bs);
                }
                const bool ddtOff = st.ddtOffNearBoundary && bs.neighbours > 0;
                const float ddt = ddtOff ? 0.0f : fs.ddt + st.ddtBoundWeight * bs.ddt;
                out.arhop[i] = a.rho * (fs.cont + bs.cont) + st.ddtCoef * ddt;
                const float ax = fs.ax + bs.ax, ay = Dim == 3 ? fs.ay + bs.ay : 0.0f;
                const float az = fs.az + bs.az;
                out.aceX[i] = ax, out.aceY[i] = ay, out.aceZ[i] = az;
                ace2Max = std::max(ace2Max, ax * ax + ay * ay + az * az);
                nuMax = std::max(nuMax, bs.nu);
                if constexpr (Visc::kSps) {
                    Sums g = fs;
                    g.gxx += bs.gxx, g.gxy += bs.gxy, g.gxz += bs.gxz;
                    g.gyy += bs.gyy, g.gyz += bs.gyz, g.gzz += bs.gzz;
                    spsStress<Dim>(g, a.rho, st.spsSmag, st.spsBlin, out.spsTauOverRho2, i);
                }
            }
        }
        // Boundary particles: DBC continuity over fluid neighbours, and optionally the force of
        // the fluid on them (the same pair terms as the fluid sees, negated: Newton's third law).
        if (st.boundaryPass) {
#pragma omp for schedule(dynamic, 64) nowait
            for (std::ptrdiff_t c = 0; c < cellCount; ++c) {
                if (bBound[c] == bBound[c + 1]) {
                    continue;
                }
                const int nr = cells.neighbourRanges(std::size_t(c), bFluid, fluidRanges);
                for (std::uint32_t i = bBound[c]; i < bBound[c + 1]; ++i) {
                    const Centre a = centreOf(arr, i, Visc::kSps);
                    Sums s;
                    if (out.boundaryForceX.empty()) {
                        for (int r = 0; r < nr; ++r) {
                            accumulate<Dim, Kern, Visc, false>(kern, arr, st.boundNeighbour, a,
                                                               fluidRanges[r].begin,
                                                               fluidRanges[r].end, s);
                        }
                    } else {
                        for (int r = 0; r < nr; ++r) {
                            accumulate<Dim, Kern, Visc, true>(kern, arr, st.boundNeighbour, a,
                                                              fluidRanges[r].begin,
                                                              fluidRanges[r].end, s);
                        }
                        const float m = state.mass[i];
                        out.boundaryForceX[i] = m * s.ax;
                        out.boundaryForceY[i] = Dim == 3 ? m * s.ay : 0.0f;
                        out.boundaryForceZ[i] = m * s.az;
                    }
                    out.arhop[i] = st.boundaryDbc ? a.rho * s.cont : 0.0f;
                }
            }
        }
    }
    out.maxima.aceMax = std::sqrt(ace2Max);
    out.maxima.viscDtMax = nuMax;
}

template <int Dim, class Kern>
void dispatchViscosity(const FluidState& s, const CellList& c, const ForceParams& p,
                       const Setup& st, ForceOutput& out) {
    const Kern kern = Kern::make(Dim, p.h);
    switch (p.viscosity) {
        case ViscosityKind::Artificial:
            return interact<Dim, Kern, ArtificialVisc>(s, c, kern, st, out);
        case ViscosityKind::Laminar:
            return interact<Dim, Kern, LaminarVisc>(s, c, kern, st, out);
        case ViscosityKind::LaminarSps:
            return interact<Dim, Kern, LaminarSpsVisc>(s, c, kern, st, out);
    }
}

template <int Dim>
void dispatchKernel(const FluidState& s, const CellList& c, const ForceParams& p, const Setup& st,
                    ForceOutput& out) {
    if (p.kernel == KernelKind::Wendland) {
        dispatchViscosity<Dim, WendlandKernel>(s, c, p, st, out);
    } else {
        dispatchViscosity<Dim, CubicSplineKernel>(s, c, p, st, out);
    }
}

void checkParams(const FluidState& s, const CellList& cells, const ForceParams& p) {
    if (p.dim != 2 && p.dim != 3) {
        throw std::invalid_argument("computeForces: dim must be 2 or 3");
    }
    if (!(p.h > 0) || !(p.eos.b > 0) || !(p.eos.rho0 > 0) || !(p.eos.gamma > 0)) {
        throw std::invalid_argument("computeForces: h, B, rho0 and gamma must be positive");
    }
    if (p.viscosity == ViscosityKind::LaminarSps && !(p.dp > 0)) {
        throw std::invalid_argument("computeForces: SPS needs dp > 0 (filter width)");
    }
    const CellGrid& g = cells.grid();
    if (g.dim != p.dim || std::abs(g.cellSize - 2 * p.h) > 1e-12 * p.h ||
        cells.beginFluid().size() != g.cellCount() + 1 ||
        cells.cellOfParticle().size() != s.size()) {
        throw std::invalid_argument(
            "computeForces: the cell list was not built for this state "
            "with cell size 2h and this dimension");
    }
    const SymTensorArrays& t = s.spsTauOverRho2;
    if (p.viscosity == ViscosityKind::LaminarSps && !t.empty() &&
        (t.xx.size() != s.size() || t.xz.size() != s.size() || t.zz.size() != s.size() ||
         (p.dim == 3 &&
          (t.xy.size() != s.size() || t.yy.size() != s.size() || t.yz.size() != s.size())))) {
        throw std::invalid_argument("computeForces: spsTauOverRho2 must be empty or sized n");
    }
}

}  // namespace

void computeForces(const FluidState& state, const CellList& cells, const ForceParams& p,
                   ForceOutput& out) {
    checkParams(state, cells, p);
    const std::size_t n = state.size();
    const std::ptrdiff_t nn = std::ptrdiff_t(n);
    const bool sps = p.viscosity == ViscosityKind::LaminarSps;
    const bool cubic = p.kernel == KernelKind::CubicSpline;
    const double c0 = p.eos.soundSpeed();

    for (std::vector<float>* v : {&out.aceX, &out.aceY, &out.aceZ, &out.arhop, &out.press}) {
        v->resize(n);
    }
    // Boundary particles get no interaction acceleration (the coupling uses boundaryForce).
    std::fill(out.aceX.begin(), out.aceX.begin() + state.nBound, 0.0f);
    std::fill(out.aceY.begin(), out.aceY.begin() + state.nBound, 0.0f);
    std::fill(out.aceZ.begin(), out.aceZ.begin() + state.nBound, 0.0f);
    std::fill(out.arhop.begin(), out.arhop.begin() + state.nBound, 0.0f);
    if (p.boundaryForce) {
        for (std::vector<float>* v :
             {&out.boundaryForceX, &out.boundaryForceY, &out.boundaryForceZ}) {
            v->assign(n, 0.0f);
        }
    } else {
        out.boundaryForceX.clear(), out.boundaryForceY.clear(), out.boundaryForceZ.clear();
    }
    if (sps) {
        out.spsTauOverRho2.assign(n, 0.0f);
    }

    // Per-particle factors: EOS pressure (notes §4), volume, pressure-form factors, tensile R.
    ForceOutput::Scratch& sc = out.scratch;
    sc.volume.resize(n), sc.pressTerm.resize(n), sc.rhoFactor.resize(n);
    sc.tensile.resize(cubic ? n : 0);
    const bool symmetric = p.pressureForm == PressureForm::Symmetric;
    const float b = float(p.eos.b), invRho0 = float(1.0 / p.eos.rho0), gamma = float(p.eos.gamma);
    const bool gamma7 = p.eos.gamma == 7.0;  // the usual value: x^7 without pow()
    // Monaghan (2000) tensile R (notes §1.3).
    constexpr float kTensilePositive = 0.01f, kTensileNegative = -0.2f;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < nn; ++i) {
        const float rho = state.rhop[i];
        const float x = rho * invRho0;
        float xg;
        if (gamma7) {
            const float x2 = x * x;
            xg = x2 * x2 * x2 * x;
        } else {
            xg = std::pow(x, gamma);
        }
        const float press = b * (xg - 1.0f);
        const float invRho = 1.0f / rho;
        out.press[i] = press;
        sc.volume[i] = state.mass[i] * invRho;
        sc.pressTerm[i] = symmetric ? press * invRho * invRho : press * invRho;
        sc.rhoFactor[i] = symmetric ? 1.0f : invRho;
        if (cubic) {
            const float pr2 = press * invRho * invRho;
            sc.tensile[i] = pr2 * (press > 0 ? kTensilePositive : kTensileNegative);
        }
    }
    // Fluid and floating |v| max (notes §6.3).
    float vel2Max = 0;
#pragma omp parallel for schedule(static) reduction(max : vel2Max)
    for (std::ptrdiff_t i = 0; i < nn; ++i) {
        const bool counts =
            state.type[i] == ParticleType::Fluid || state.type[i] == ParticleType::Floating;
        const float vy = p.dim == 3 ? state.velY[i] : 0.0f;
        const float v2 = state.velX[i] * state.velX[i] + vy * vy + state.velZ[i] * state.velZ[i];
        vel2Max = std::max(vel2Max, counts ? v2 : 0.0f);
    }
    out.maxima.velMax = std::sqrt(vel2Max);

    // SPS stresses of the previous evaluation; none yet means zero.
    std::vector<float> zeros;
    const SymTensorArrays& tau = state.spsTauOverRho2;
    const bool tauGiven = sps && !tau.empty();
    if (sps && !tauGiven) {
        zeros.assign(n, 0.0f);
    }
    auto tauPtr = [&](const std::vector<float>& v) -> const float* {
        if (!sps) {
            return nullptr;
        }
        if (!tauGiven || v.empty()) {
            return zeros.data();
        }
        return v.data();
    };

    Setup st;
    st.arrays =
        PairArrays{state.posX.data(),   state.posY.data(),   state.posZ.data(),
                   state.velX.data(),   state.velY.data(),   state.velZ.data(),
                   state.rhop.data(),   state.mass.data(),   sc.volume.data(),
                   sc.pressTerm.data(), sc.rhoFactor.data(), cubic ? sc.tensile.data() : nullptr,
                   tauPtr(tau.xx),      tauPtr(tau.xy),      tauPtr(tau.xz),
                   tauPtr(tau.yy),      tauPtr(tau.yz),      tauPtr(tau.zz)};
    PairConstants k;
    k.kernelSize2 = float(4.0 * p.h * p.h);
    k.eta2 = float(p.eta2());
    k.artViscCoef = float(-2.0 * p.viscoValue * c0 * p.h);  // Pi_ab with rho_bar = (ra+rb)/2
    k.laminarCoef = float(4.0 * p.viscoValue);
    const bool fourtakas = p.densityDiffusion == DensityDiffusion::Fourtakas ||
                           p.densityDiffusion == DensityDiffusion::FourtakasFull;
    if (fourtakas) {
        const double inv = 1.0 / p.eos.gamma;  // (1+x)^inv - 1 = inv x + ...
        k.ddtgz = float(p.eos.rho0 * std::abs(p.gravityZ) / p.eos.b);
        k.hydroC1 = float(p.eos.rho0 * inv);
        k.hydroC2 = float(p.eos.rho0 * inv * (inv - 1) / 2);
        k.hydroC3 = float(p.eos.rho0 * inv * (inv - 1) * (inv - 2) / 6);
    }
    st.fluidNeighbour = k;
    st.boundNeighbour = k;
    st.boundNeighbour.artViscCoef = float(k.artViscCoef * p.viscoBoundFactor);

    // Density diffusion coefficient and its boundary rules (notes §2.2, §2.3; doc/theory.md).
    const bool ddtOn = p.densityDiffusion != DensityDiffusion::None;
    st.ddtCoef = ddtOn ? float(p.ddtValue * 2.0 * p.h * c0) : 0.0f;
    const bool dbc = p.boundaryDensity == BoundaryDensity::Dbc;
    switch (p.densityDiffusion) {
        case DensityDiffusion::None:
            break;
        case DensityDiffusion::Molteni:
            st.ddtOffNearBoundary = dbc;
            st.ddtBoundWeight = dbc ? 0.0f : 1.0f;
            break;
        case DensityDiffusion::Fourtakas:
            st.ddtOffNearBoundary = true;
            break;
        case DensityDiffusion::FourtakasFull:
            st.ddtBoundWeight = 0.0f;
            break;
    }
    if (sps) {
        const double delta = p.dp / std::sqrt(double(p.dim));  // notes §3.2
        st.spsSmag = float(2.0 / 3.0 * kSmagorinsky * delta * kSmagorinsky * delta);
        st.spsBlin = float(2.0 / 3.0 * kBlin * delta * delta);
    }
    st.boundaryDbc = dbc;
    st.boundaryPass = dbc || p.boundaryForce;

    if (p.dim == 2) {
        dispatchKernel<2>(state, cells, p, st, out);
    } else {
        dispatchKernel<3>(state, cells, p, st, out);
    }
}

}  // namespace blocksph::sph
