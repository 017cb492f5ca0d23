// Writes sample VTK files with known values for tests/validation/check_vtk.py, which loads them
// with the real VTK library. The values follow formulas that check_vtk.py recomputes; keep the
// two files in step. Usage: vtk_sample_writer <output folder>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "io/VtkWriter.h"

namespace {

using namespace blocksph;

constexpr std::size_t kParticles = 20;
/// Every fifth particle (i % 5 == 4) is left out, to check that the subset is written.
constexpr std::size_t kSkipEvery = 5;

ParticleSet sampleParticles() {
    ParticleSet p;
    p.resize(kParticles);
    for (std::size_t i = 0; i < kParticles; ++i) {
        const double x = static_cast<double>(i);
        const auto f = static_cast<float>(i);
        p.id[i] = static_cast<std::uint32_t>(1000 + i);
        p.type[i] = static_cast<ParticleType>(i % 4);
        p.mk[i] = static_cast<std::uint16_t>(2 + i % 5);
        p.pos[i] = Vec3(0.1 * x, 0.25, -0.5 * x + 1e-9);
        p.vel[i] = Vec3f(f, -0.5f * f, 0.25f * f);
        p.rhop[i] = 1000.0f + f;
        p.mass[i] = 0.125f * (f + 1.0f);
        p.normalGeometric[i] = p.type[i] == ParticleType::Fluid ? Vec3f::Zero() : Vec3f(1, 0, 0);
        p.normalEstimated[i] = Vec3f(0, 0, 0.5f * f);
        p.surfaceOffset[i] = 0.25f * f;
    }
    return p;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: vtk_sample_writer <output folder>\n");
        return 2;
    }
    try {
        const std::filesystem::path dir = argv[1];
        std::filesystem::create_directories(dir);
        const ParticleSet p = sampleParticles();
        std::vector<bool> keep(kParticles);
        for (std::size_t i = 0; i < kParticles; ++i)
            keep[i] = i % kSkipEvery != kSkipEvery - 1;
        io::writeParticlesVtp((dir / "particles.vtp").string(), p, keep);
        io::writeParticlesVtp((dir / "empty.vtp").string(), ParticleSet{}, {});
        // A tetrahedron: its four faces plus two edges drawn as lines.
        const std::vector<Vec3> corners = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0),
                                           Vec3(0, 0, 1)};
        io::writeVtpMesh((dir / "mesh.vtp").string(), corners, {{0, 1}, {2, 3}},
                         {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}, {11, 12, 21, 22, 23, 24});
        io::PvdWriter pvd((dir / "series.pvd").string());
        pvd.add(0.0, "particles.vtp");
        pvd.add(0.5, "empty.vtp");
        pvd.add(1.25, "mesh.vtp");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "vtk_sample_writer: %s\n", e.what());
        return 1;
    }
    return 0;
}
