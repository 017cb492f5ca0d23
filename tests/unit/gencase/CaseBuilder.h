#pragma once
// Builds casedef::CaseDef objects directly (no XML reader) for the gencase tests.
#include <algorithm>
#include <cmath>
#include <utility>

#include "casedef/CaseDef.h"
#include "gencase/Generator.h"

namespace blocksph::gencase::testing {

struct CaseBuilder {
    casedef::CaseDef c;
    CaseBuilder(double dp, const Vec3& pmin, const Vec3& pmax) {
        c.definition.dp = dp;
        c.definition.pointmin = pmin;
        c.definition.pointmax = pmax;
        c.file = "test.xml";
    }
    template <typename Cmd>
    CaseBuilder& add(Cmd cmd, int line = 0) {
        c.commands.push_back(casedef::CommandEntry{casedef::Command{std::move(cmd)},
                                                   SourceLocation{"test.xml", line}});
        return *this;
    }
    CaseBuilder& fluid(int mk) { return add(casedef::CmdSetMkFluid{mk}); }
    CaseBuilder& bound(int mk) { return add(casedef::CmdSetMkBound{mk}); }
    CaseBuilder& mode(casedef::DrawMode m) { return add(casedef::CmdSetDrawMode{m}); }
    CaseBuilder& box(const Vec3& point, const Vec3& size, unsigned faces = 0,
                     casedef::NormalSide side = casedef::NormalSide::Auto) {
        casedef::CmdDrawBox b;
        b.solidFill = faces == 0;
        b.faces = faces;
        b.point = point;
        b.size = size;
        b.normals = side;
        return add(b);
    }
    GeneratedParticles run() const { return generate(c); }
};

inline std::size_t countType(const ParticleSet& p, ParticleType t) {
    std::size_t n = 0;
    for (auto x : p.type) {
        n += x == t;
    }
    return n;
}

/// Angle in degrees between two vectors.
inline double angleDeg(const Vec3& a, const Vec3& b) {
    const double c = a.normalized().dot(b.normalized());
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

}  // namespace blocksph::gencase::testing
