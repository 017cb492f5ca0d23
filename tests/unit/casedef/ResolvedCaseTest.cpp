// writeResolvedCase / readResolvedCase round trip, and the copy of the source case.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "CasedefTestSupport.h"
#include "casedef/ResolvedCase.h"

namespace blocksph::casedef {
namespace {

using testing::dataDir;
using testing::scratchDir;

ResolvedCase sampleResolved() {
    ResolvedCase r;
    r.constants.is2D = false;
    r.constants.dim = 3;
    r.constants.dp = 0.02;
    r.constants.gravity = Vec3(0.1, 0, -9.81);
    r.constants.rhop0 = 1025;
    r.constants.rhopgradient = RhopGradient::MaxWaterHeight;
    r.constants.hswl = 0.5;
    r.constants.speedsystem = std::sqrt(9.81 * 0.5);
    r.constants.coefsound = 15;
    r.constants.speedsound = 15 * std::sqrt(9.81 * 0.5);
    r.constants.coefh = 1.5 / std::sqrt(3.0);
    r.constants.h = 0.03;
    r.constants.b = 1.0 / 3.0 * 1e5;  // a value with no short decimal form
    r.constants.massbound = 1025 * 8e-6;
    r.constants.massfluid = 1025 * 8e-6;
    r.blocks = {{ParticleType::Fixed, 0, 11, 0, 100},
                {ParticleType::Moving, 4, 15, 100, 20},
                {ParticleType::Floating, 2, 13, 120, 30},
                {ParticleType::Floating, 6, 17, 150, 5},
                {ParticleType::Fluid, 2, 3, 155, 1000}};
    BodyMassProperties a;
    a.mkbound = 2;
    a.mk = 13;
    a.mass = 0.123456789012345678;
    a.massParticle = a.mass / 30;
    a.center = Vec3(1, 0.25, 0.8);
    a.inertia << 0.1, 1e-17, 0, 1e-17, 0.2, 0, 0, 0, 0.3;
    a.centerGiven = true;
    BodyMassProperties b;
    b.mkbound = 6;
    b.mk = 17;
    b.mass = 3.5;
    b.massParticle = 0.7;
    b.center = Vec3(M_PI, -M_E, 1e-300);
    b.inertia = Mat3::Identity() * 2.0 / 3.0;
    b.inertiaGiven = true;
    r.bodies = {a, b};
    r.particleFile = "full.bsph";
    r.domainMin = Vec3(-0.1, -0.2, -0.3);
    r.domainMax = Vec3(2.5, 1.5, 3.25);
    r.np = 1155;
    r.nfixed = 100;
    r.nmoving = 20;
    r.nfloating = 35;
    r.nfluid = 1000;
    return r;
}

TEST(ResolvedCase, RoundTripIsExact) {
    const CaseDef c = readCase(dataDir() + "/full_Def.xml");
    const ResolvedCase r = sampleResolved();
    const std::string out = (scratchDir() / "full_resolved.xml").string();
    writeResolvedCase(c, r, out);
    const ResolvedCase back = readResolvedCase(out);
    const ResolvedConstants &k = r.constants, &kb = back.constants;
    EXPECT_EQ(kb.is2D, k.is2D);
    EXPECT_EQ(kb.dim, k.dim);
    EXPECT_EQ(kb.gravity, k.gravity);
    EXPECT_EQ(kb.rhopgradient, k.rhopgradient);
    for (auto [x, y] : {std::pair{k.dp, kb.dp},
                        {k.rhop0, kb.rhop0},
                        {k.hswl, kb.hswl},
                        {k.speedsystem, kb.speedsystem},
                        {k.speedsound, kb.speedsound},
                        {k.coefh, kb.coefh},
                        {k.h, kb.h},
                        {k.b, kb.b},
                        {k.massbound, kb.massbound},
                        {k.massfluid, kb.massfluid},
                        {k.gamma, kb.gamma},
                        {k.cflnumber, kb.cflnumber},
                        {k.coefsound, kb.coefsound},
                        {k.posy2D, kb.posy2D}}) {
        EXPECT_EQ(x, y);  // bit-exact: %.17g round-trips
    }
    ASSERT_EQ(back.blocks.size(), r.blocks.size());
    for (std::size_t i = 0; i < r.blocks.size(); ++i) {
        EXPECT_EQ(back.blocks[i].type, r.blocks[i].type);
        EXPECT_EQ(back.blocks[i].mkLocal, r.blocks[i].mkLocal);
        EXPECT_EQ(back.blocks[i].mk, r.blocks[i].mk);
        EXPECT_EQ(back.blocks[i].begin, r.blocks[i].begin);
        EXPECT_EQ(back.blocks[i].count, r.blocks[i].count);
    }
    ASSERT_EQ(back.bodies.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(back.bodies[i].mkbound, r.bodies[i].mkbound);
        EXPECT_EQ(back.bodies[i].mk, r.bodies[i].mk);
        EXPECT_EQ(back.bodies[i].mass, r.bodies[i].mass);
        EXPECT_EQ(back.bodies[i].massParticle, r.bodies[i].massParticle);
        EXPECT_EQ(back.bodies[i].center, r.bodies[i].center);
        EXPECT_EQ(back.bodies[i].inertia, r.bodies[i].inertia);
        EXPECT_EQ(back.bodies[i].centerGiven, r.bodies[i].centerGiven);
        EXPECT_EQ(back.bodies[i].inertiaGiven, r.bodies[i].inertiaGiven);
    }
    EXPECT_EQ(back.particleFile, "full.bsph");
    EXPECT_EQ(back.domainMin, r.domainMin);
    EXPECT_EQ(back.domainMax, r.domainMax);
    EXPECT_EQ(back.np, 1155u);
    EXPECT_EQ(back.nfloating, 35u);

    // The copy is still a valid case with the same definition (readCase skips the resolved parts),
    // and resolving it again replaces the sections instead of adding a second copy.
    const CaseDef again = readCase(out);
    EXPECT_EQ(again.commands.size(), c.commands.size());
    EXPECT_EQ(again.parameters.given.size(), c.parameters.given.size());
    const std::string out2 = (scratchDir() / "full_resolved2.xml").string();
    writeResolvedCase(again, r, out2);
    std::stringstream text;
    text << std::ifstream(out2).rdbuf();
    const std::string s = text.str();
    EXPECT_EQ(s.find("<particles"), s.rfind("<particles"));
    EXPECT_EQ(readResolvedCase(out2).blocks.size(), r.blocks.size());
}

TEST(ResolvedCase, NotResolvedCaseIsAnInputError) {
    try {
        readResolvedCase(dataDir() + "/full_Def.xml");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.element(), "<execution>");
        EXPECT_NE(std::string(e.what()).find("run gencase"), std::string::npos);
    }
}

TEST(ResolvedCase, InconsistentCountsNameTheLine) {
    const CaseDef c = readCase(dataDir() + "/full_Def.xml");
    ResolvedCase r = sampleResolved();
    r.np = 1154;
    const std::string out = (scratchDir() / "bad_resolved.xml").string();
    writeResolvedCase(c, r, out);
    std::stringstream text;
    text << std::ifstream(out).rdbuf();
    const int line = testing::lineOf(text.str(), "<particles ");
    try {
        readResolvedCase(out);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().line, line);
        EXPECT_NE(std::string(e.what()).find("1155"), std::string::npos);
    }
}

}  // namespace
}  // namespace blocksph::casedef
