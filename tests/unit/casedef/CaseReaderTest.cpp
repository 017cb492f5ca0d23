// readCase on valid inputs: the two DualSPHysics examples (when ../shared exists) and our own
// test case that uses every accepted element (tests/data/casedef/full_Def.xml).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "CasedefTestSupport.h"

namespace blocksph::casedef {
namespace {

using testing::dataDir;
using testing::sharedExamplesDir;

constexpr double kExact = 1e-12;
constexpr double kPi = 3.14159265358979323846;

template <class T>
int countOf(const CaseDef& c) {
    int n = 0;
    for (const CommandEntry& e : c.commands)
        n += std::holds_alternative<T>(e.command) ? 1 : 0;
    return n;
}

TEST(CaseReaderExamples, DambreakVal2D) {
    const std::string file = sharedExamplesDir() + "/CaseDambreakVal2D_Def.xml";
    if (!std::filesystem::exists(file))
        GTEST_SKIP() << "shared examples not available";
    const CaseDef c = readCase(file);
    EXPECT_DOUBLE_EQ(c.definition.dp, 0.01);
    EXPECT_TRUE(c.definition.is2D());
    EXPECT_EQ(c.definition.pointmin, Vec3(-1, 0, -1));
    EXPECT_EQ(c.definition.pointmax, Vec3(4.5, 0, 3.5));
    EXPECT_EQ(c.definition.pointref, Vec3(0, 0, 0));
    ASSERT_TRUE(c.constants.coefh.has_value());
    EXPECT_DOUBLE_EQ(*c.constants.coefh, 1.0);
    EXPECT_FALSE(c.constants.hdp.has_value());  // <_hdp> is disabled
    EXPECT_TRUE(c.constants.hswl.automatic);
    EXPECT_EQ(c.constants.rhopgradient, RhopGradient::WaterColumn);
    // setdrawmode, setmkfluid, drawbox, setmkbound, drawbox
    ASSERT_EQ(c.commands.size(), 5u);
    EXPECT_EQ(countOf<CmdDrawBox>(c), 2);
    const auto& walls = std::get<CmdDrawBox>(c.commands[4].command);
    EXPECT_FALSE(walls.solidFill);
    EXPECT_EQ(walls.faces, unsigned(kFaceBottom | kFaceLeft | kFaceRight | kFaceFront | kFaceBack));
    EXPECT_EQ(walls.size, Vec3(4, 2, 3));
    EXPECT_EQ(c.commands[4].loc.line, 34);  // the second <drawbox>
    const ExecutionParameters& p = c.parameters;
    EXPECT_EQ(p.stepAlgorithm, 1);
    EXPECT_EQ(p.verletSteps, 40);
    EXPECT_EQ(p.kernel, 2);
    ASSERT_TRUE(p.visco.has_value());
    EXPECT_DOUBLE_EQ(*p.visco, 0.02);
    EXPECT_EQ(p.densityDT, 2);
    EXPECT_DOUBLE_EQ(*p.timeMax, 2.0);
    EXPECT_DOUBLE_EQ(*p.timeOut, 0.01);
    EXPECT_EQ(p.given.size(), 25u);
    EXPECT_EQ(p.domainMax[2].mode, DomainBound::Mode::DefaultPercent);
    EXPECT_DOUBLE_EQ(p.domainMax[2].value, 50);
    EXPECT_EQ(p.domainMin[0].mode, DomainBound::Mode::Default);
    // Gauges: <default> with savevtkpart/output (the others disabled), two swl gauges.
    EXPECT_TRUE(c.gaugeDefaults.savevtkpart);
    EXPECT_TRUE(c.gaugeDefaults.output);
    EXPECT_EQ(c.gaugeDefaults.computedt, -1);
    ASSERT_EQ(c.gauges.size(), 2u);
    EXPECT_EQ(c.gauges[0].name, "Swl_x02");
    EXPECT_NEAR(c.gauges[0].pointdp, 0.005, kExact);
    EXPECT_EQ(c.gauges[0].computedt, -1);
    EXPECT_EQ(c.gauges[1].computedt, 0.005);
    EXPECT_EQ(c.gauges[1].point2, Vec3(4.05, 0, 0.03));
}

TEST(CaseReaderExamples, Dambreak3D) {
    const std::string file = sharedExamplesDir() + "/CaseDambreak_Def.xml";
    if (!std::filesystem::exists(file))
        GTEST_SKIP() << "shared examples not available";
    const CaseDef c = readCase(file);
    EXPECT_DOUBLE_EQ(c.definition.dp, 0.0085);
    EXPECT_FALSE(c.definition.is2D());
    EXPECT_EQ(c.definition.pointref, c.definition.pointmin);  // no <pointref>
    ASSERT_EQ(c.commands.size(), 14u);
    const auto& shape = std::get<CmdSetShapeMode>(c.commands[0].command);
    EXPECT_EQ(shape.flags, unsigned(kShapeDp | kShapeBound));
    EXPECT_EQ(countOf<CmdDrawBox>(c), 5);
    EXPECT_EQ(countOf<CmdShapeOut>(c), 2);
    EXPECT_EQ(countOf<CmdSetMkVoid>(c), 1);
    EXPECT_EQ(countOf<CmdSetMkBound>(c), 3);
    EXPECT_EQ(std::get<CmdShapeOut>(c.commands[6].command).file, "Box");
    EXPECT_EQ(c.parameters.kernel, 1);
    EXPECT_DOUBLE_EQ(*c.parameters.visco, 0.1);
    EXPECT_DOUBLE_EQ(*c.parameters.timeMax, 1.6);
    EXPECT_TRUE(c.gauges.empty());
}

class FullCase : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { c_ = new CaseDef(readCase(dataDir() + "/full_Def.xml")); }
    static void TearDownTestSuite() { delete c_; }
    static const CaseDef& c() { return *c_; }
    static CaseDef* c_;
};
CaseDef* FullCase::c_ = nullptr;

TEST_F(FullCase, Constants) {
    const ConstantsDef& k = c().constants;
    EXPECT_EQ(k.rhop0, 1025);
    EXPECT_EQ(k.rhopgradient, RhopGradient::MaxWaterHeight);
    EXPECT_FALSE(k.hswl.automatic);
    EXPECT_EQ(k.hswl.value, 0.5);
    EXPECT_TRUE(k.speedsound.automatic);
    EXPECT_EQ(k.coefsound, 15);
    EXPECT_EQ(*k.hdp, 1.5);
    EXPECT_FALSE(k.coefh.has_value());
    EXPECT_EQ(k.cflnumber, 0.25);
    EXPECT_EQ(c().mkconfig.boundcount, 100);
    EXPECT_EQ(c().mkconfig.fluidcount, 5);
}

TEST_F(FullCase, ListsAreExpandedInline) {
    // runlist outer -> runlist walls -> setmkbound + drawbox, in mainlist order
    ASSERT_GE(c().commands.size(), 5u);
    EXPECT_TRUE(std::holds_alternative<CmdSetShapeMode>(c().commands[0].command));
    EXPECT_TRUE(std::holds_alternative<CmdSetDrawMode>(c().commands[1].command));
    EXPECT_EQ(std::get<CmdSetMkBound>(c().commands[2].command).mk, 0);
    const auto& box = std::get<CmdDrawBox>(c().commands[3].command);
    EXPECT_EQ(box.size, Vec3(1.5, 0.5, 1));  // from <endpoint>
    EXPECT_EQ(box.normals, NormalSide::Inward);
    EXPECT_EQ(c().commands[3].loc.line, 28);  // the <drawbox> inside <list name="walls">
    EXPECT_EQ(c().commands.size(), 27u);
}

TEST_F(FullCase, Shapes) {
    const auto find = [&](auto tag) -> const auto& {
        using T = decltype(tag);
        for (const CommandEntry& e : c().commands) {
            if (const T* v = std::get_if<T>(&e.command))
                return *v;
        }
        throw std::runtime_error("command not found");
    };
    const auto& cyl = find(CmdDrawCylinder{});
    EXPECT_EQ(cyl.radius, 0.1);
    EXPECT_EQ(cyl.mask, 3u);  // "1 | 2" = faces 1 and 2
    EXPECT_EQ(cyl.p2, Vec3(0.5, 0.5, 0.5));
    EXPECT_EQ(find(CmdDrawSphere{}).center, Vec3(1, 0.25, 0.8));
    EXPECT_EQ(find(CmdDrawPolygon{}).mask, 4u);  // plain number = bits
    EXPECT_EQ(find(CmdDrawPrism{}).points.size(), 6u);
    EXPECT_EQ(find(CmdDrawPrism{}).mask, 5u);  // "1 | 3" = bits 1 and 4
    EXPECT_EQ(find(CmdDrawBeach{}).points.size(), 3u);
    const auto& rot = find(CmdRotate{});
    EXPECT_EQ(rot.angleDeg, 30);
    EXPECT_EQ(rot.axis, Vec3(0, 0, 1));
    EXPECT_EQ(find(CmdScale{}).factor, Vec3(2, 2, 2));
    const auto& stl = find(CmdDrawFileStl{});
    EXPECT_TRUE(std::filesystem::equivalent(stl.file, dataDir() + "/unit_box.stl"));
    EXPECT_TRUE(stl.autofill);
    EXPECT_TRUE(stl.center);
    EXPECT_EQ(stl.scale, Vec3(0.1, 0.1, 0.1));
    EXPECT_EQ(stl.rotateDeg, Vec3(90, 0, 45));
    EXPECT_EQ(stl.normals, NormalSide::Outward);
    const auto& fill = find(CmdFillBox{});
    EXPECT_EQ(fill.seed, Vec3(0.7, 0.25, 0.2));
    EXPECT_EQ(fill.modes, (1u << unsigned(FillMode::Void)) | (1u << unsigned(FillMode::Border)));
    EXPECT_EQ(find(CmdFillPoint{}).modes, 1u << unsigned(FillMode::Void));
    EXPECT_EQ(find(CmdShapeOut{}).file, "Walls");
    EXPECT_TRUE(find(CmdShapeOut{}).reset);
    EXPECT_EQ(find(CmdSetShapeMode{}).flags, unsigned(kShapeActual | kShapeBound));
}

TEST_F(FullCase, Floatings) {
    ASSERT_EQ(c().floatings.size(), 2u);
    const FloatingDef* f = c().floating(2);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(*f->rhopbody, 2400);
    EXPECT_FALSE(f->massbody.has_value());
    EXPECT_EQ(*f->center, Vec3(1, 0.25, 0.8));
    EXPECT_EQ(f->inertia->diagonal(), Vec3(0.1, 0.2, 0.3));
    EXPECT_EQ((*f->inertia)(0, 1), 0);
    EXPECT_EQ(f->linearvelini, Vec3(1, 0, 0));
    EXPECT_EQ(f->angularvelini, Vec3(0, 0, 0.5));
    EXPECT_EQ(f->translationDOF, Eigen::Vector3i(1, 0, 1));
    EXPECT_EQ(f->rotationDOF, Eigen::Vector3i(0, 1, 0));
    EXPECT_EQ(f->property, "steel");
    // halfway between (0,0,0) at t=0 and (10,0,-4) at t=2
    EXPECT_TRUE(f->linearforce.at(1.0).isApprox(Vec3(5, 0, -2), kExact));
    const FloatingDef* g = c().floating(6);
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(*g->massbody, 3.5);
    Mat3 expected;
    expected << 2, 0.1, 0, 0.1, 3, 0, 0, 0, 4;
    EXPECT_EQ(*g->inertia, expected);
    EXPECT_EQ(g->angularforce.at(0), Vec3(0, 1, 0));
    EXPECT_EQ(c().floating(1), nullptr);
}

TEST_F(FullCase, Properties) {
    const Properties& p = c().properties;
    ASSERT_EQ(p.materials.size(), 2u);  // steel from materials.xml (the disabled one skipped)
    EXPECT_EQ(p.materials[0].name, "steel");
    EXPECT_EQ(*p.materials[0].youngModulus, 2.1e11);
    EXPECT_EQ(*p.materials[0].sfric, 0.45);
    EXPECT_NE(p.materials[0].loc.file.find("materials.xml"), std::string::npos);
    EXPECT_EQ(p.materials[1].name, "concrete");
    EXPECT_FALSE(p.materials[1].sfric.has_value());
    ASSERT_EQ(p.links.size(), 1u);
    EXPECT_EQ(p.links[0].mkbounds, (std::vector<int>{0, 1, 6}));
    // floating property attribute first, then links
    EXPECT_EQ(p.forMkbound(2, c().floatings)->name, "steel");
    EXPECT_EQ(p.forMkbound(6, c().floatings)->name, "concrete");
    EXPECT_EQ(p.forMkbound(1, c().floatings)->name, "concrete");
    EXPECT_EQ(p.forMkbound(3, c().floatings), nullptr);
}

TEST_F(FullCase, Motion) {
    ASSERT_EQ(c().motions.size(), 2u);
    const MotionObject& m = c().motions[0];
    EXPECT_EQ(m.mkbound, 4);
    EXPECT_EQ(m.beginMov, 1);
    EXPECT_EQ(m.start, 0.5);
    EXPECT_EQ(*m.finish, 3);
    ASSERT_EQ(m.segments.size(), 4u);
    EXPECT_TRUE(std::holds_alternative<MvWait>(m.segments[0].kind));
    EXPECT_EQ(m.segments[0].next, 2);
    EXPECT_EQ(std::get<MvRect>(m.segments[1].kind).vel, Vec3(0.1, 0, 0));
    const auto& sinu = std::get<MvRectSinu>(m.segments[2].kind);
    EXPECT_EQ(sinu.phase.x(), 1.5);  // radians as given
    const auto& rot = std::get<MvRot>(m.segments[3].kind);
    EXPECT_NEAR(rot.vel, kPi / 2, kExact);  // 90 deg/s by default
    EXPECT_EQ(m.segments[3].duration, -1);
    EXPECT_TRUE(c().isMoving(4));
    EXPECT_TRUE(c().isMoving(10));
    EXPECT_FALSE(c().isMoving(2));
}

TEST_F(FullCase, Execution) {
    ASSERT_EQ(c().pistons.size(), 1u);
    const PistonDef& p = c().pistons[0];
    EXPECT_EQ(p.mkbound, 10);
    EXPECT_EQ(p.start, 0.1);
    EXPECT_EQ(p.depth, 0.4);
    EXPECT_EQ(p.waveorder, WaveOrder::Second);
    EXPECT_EQ(p.waveheight, 0.06);
    EXPECT_EQ(p.waveperiod, 1.5);
    EXPECT_EQ(p.ramp, 2);
    const GaugeDefaults& d = c().gaugeDefaults;
    EXPECT_TRUE(d.savevtkpart);
    EXPECT_EQ(d.computedt, 0.01);
    EXPECT_EQ(d.computetimeStart, 0.1);
    EXPECT_EQ(d.computetimeEnd, 2);
    EXPECT_EQ(d.outputdt, 0.02);
    EXPECT_EQ(d.outputtimeEnd, 3);
    ASSERT_EQ(c().gauges.size(), 3u);
    EXPECT_EQ(c().gauges[0].kind, GaugeKind::Swl);
    EXPECT_NEAR(c().gauges[0].pointdp, 0.01, kExact);
    EXPECT_EQ(c().gauges[0].masslimit, 0.4);
    EXPECT_EQ(c().gauges[0].computedt, 0.005);
    EXPECT_EQ(c().gauges[1].kind, GaugeKind::Velocity);
    EXPECT_EQ(c().gauges[1].point0, Vec3(0.5, 0.25, 0.1));
    EXPECT_EQ(c().gauges[2].kind, GaugeKind::MaxZ);
    EXPECT_TRUE(c().gauges[2].point2.isApprox(Vec3(0.3, 0.25, 1.2), kExact));
    const ExecutionParameters& e = c().parameters;
    EXPECT_EQ(e.stepAlgorithm, 2);
    EXPECT_EQ(e.boundary, 2);
    EXPECT_EQ(e.rigidAlgorithm, 2);
    EXPECT_EQ(e.demModel, 1);
    EXPECT_EQ(e.demNormals, 2);
    EXPECT_EQ(*e.staticSpeedThreshold, 1e-3);
    EXPECT_EQ(e.timeOutExtra, 0.005);
    EXPECT_FALSE(e.visco.has_value());
    EXPECT_EQ(e.domainMin[0].mode, DomainBound::Mode::Value);
    EXPECT_EQ(e.domainMin[0].value, 0.5);
    EXPECT_EQ(e.domainMin[1].mode, DomainBound::Mode::DefaultPlus);
    EXPECT_EQ(e.domainMin[1].value, -1);
    EXPECT_EQ(e.domainMin[2].mode, DomainBound::Mode::DefaultPercent);
    EXPECT_EQ(e.domainMin[2].value, -10);
    EXPECT_EQ(e.domainMax[1].value, 0.25);
    EXPECT_EQ(e.given.at("TimeMax").line, 207);
}

}  // namespace
}  // namespace blocksph::casedef
