// STL reader validation and STL shapes vs the equivalent drawbox (doc/gencase.md "STL").
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "CaseBuilder.h"
#include "gencase/StlReader.h"

namespace blocksph::gencase {
namespace {

using namespace casedef;
using testing::CaseBuilder;
namespace fs = std::filesystem;

/// 12 triangles of the cube [lo, hi], outward by the right-hand rule.
std::vector<std::array<Vec3, 3>> cubeTriangles(const Vec3& lo, const Vec3& hi) {
    auto v = [&](int c) {
        return Vec3(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z());
    };
    static const int q[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    std::vector<std::array<Vec3, 3>> t;
    for (const auto& f : q) {
        t.push_back({v(f[0]), v(f[1]), v(f[2])});
        t.push_back({v(f[0]), v(f[2]), v(f[3])});
    }
    return t;
}

class StlTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ =
            fs::temp_directory_path() /
            ("blocksph_stl_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string write(const std::string& name, const std::string& bytes) {
        const std::string path = (dir_ / name).string();
        std::ofstream(path, std::ios::binary) << bytes;
        return path;
    }
    std::string ascii(const std::vector<std::array<Vec3, 3>>& tris) {
        std::string s = "solid cube\n";
        char buf[200];
        for (const auto& t : tris) {
            s += "  facet normal 0 0 0\n    outer loop\n";
            for (const auto& v : t) {
                std::snprintf(buf, sizeof buf, "      vertex %.17g %.17g %.17g\n", v.x(), v.y(),
                              v.z());
                s += buf;
            }
            s += "    endloop\n  endfacet\n";
        }
        return s + "endsolid cube\n";
    }
    std::string binary(const std::vector<std::array<Vec3, 3>>& tris) {
        std::string s(80, ' ');
        s.replace(0, 5, "solid");  // binary files often start with "solid" too
        const std::uint32_t n = static_cast<std::uint32_t>(tris.size());
        s.append(reinterpret_cast<const char*>(&n), 4);
        for (const auto& t : tris) {
            float rec[12] = {0, 0, 0};
            for (int k = 0; k < 3; ++k) {
                for (int a = 0; a < 3; ++a) {
                    rec[3 + 3 * k + a] = static_cast<float>(t[k][a]);
                }
            }
            s.append(reinterpret_cast<const char*>(rec), sizeof rec);
            s.append(2, '\0');
        }
        return s;
    }
    std::size_t countStl(const std::string& file, DrawMode mode, bool is2D, bool autofill = false) {
        CaseBuilder b(0.1, Vec3(-0.5, is2D ? 0.25 : -0.5, -0.5), Vec3(1, is2D ? 0.25 : 1, 1));
        CmdDrawFileStl stl;
        stl.file = file;
        stl.autofill = autofill;
        b.mode(mode).bound(0).add(stl);
        return b.run().particles.size();
    }
    std::size_t countBox(const Vec3& lo, const Vec3& hi, DrawMode mode, bool is2D) {
        CaseBuilder b(0.1, Vec3(-0.5, is2D ? 0.25 : -0.5, -0.5), Vec3(1, is2D ? 0.25 : 1, 1));
        b.mode(mode).bound(0).box(lo, hi - lo);
        return b.run().particles.size();
    }
    fs::path dir_;
};

TEST_F(StlTest, AsciiAndBinaryCubesMatchDrawbox) {
    // An aligned cube and one off the lattice; every draw mode; 3D and the 2D cross-section.
    for (const auto& [lo, hi] : {std::pair{Vec3(0, 0, 0), Vec3(0.5, 0.5, 0.5)},
                                 std::pair{Vec3(0.03, 0.07, 0.12), Vec3(0.52, 0.46, 0.61)}}) {
        const auto tris = cubeTriangles(lo, hi);
        const std::string a = write("a.stl", ascii(tris)), b = write("b.stl", binary(tris));
        for (DrawMode mode : {DrawMode::Full, DrawMode::Face, DrawMode::Solid}) {
            for (bool is2D : {false, true}) {
                const std::size_t expected = countBox(lo, hi, mode, is2D);
                EXPECT_GT(expected, 0u);
                EXPECT_EQ(countStl(a, mode, is2D), expected) << "ascii " << toString(mode) << is2D;
                EXPECT_EQ(countStl(b, mode, is2D), expected) << "binary " << toString(mode) << is2D;
            }
        }
        // Face mode + autofill = full.
        EXPECT_EQ(countStl(a, DrawMode::Face, false, true),
                  countBox(lo, hi, DrawMode::Full, false));
    }
}

TEST_F(StlTest, ReversedWindingGivesTheSameInterior) {
    auto tris = cubeTriangles(Vec3(0, 0, 0), Vec3(0.5, 0.5, 0.5));
    for (auto& t : tris) {
        std::swap(t[1], t[2]);
    }
    EXPECT_EQ(countStl(write("r.stl", ascii(tris)), DrawMode::Solid, false), 64u);
}

TEST_F(StlTest, MalformedFilesAreInputErrors) {
    const auto tris = cubeTriangles(Vec3(0, 0, 0), Vec3(0.5, 0.5, 0.5));
    const std::string good = ascii(tris);
    std::string badKeyword = good;
    badKeyword.replace(badKeyword.find("outer loop"), 10, "outer lop ");
    std::string badNumber = good;
    badNumber.replace(badNumber.find("vertex ") + 7, 1, "x");
    std::string nan = good;
    nan.replace(nan.find("vertex ") + 7, 1, "nan");
    const std::string bin = binary(tris);
    const std::map<std::string, std::string> cases = {
        {"keyword.stl", badKeyword},
        {"number.stl", badNumber},
        {"nan.stl", nan},
        {"truncated.stl", bin.substr(0, bin.size() - 7)},
        {"empty_ascii.stl", "solid x\nendsolid x\n"},
        {"empty_binary.stl", binary({})},
        {"garbage.stl", std::string("\x01\x02\x03", 3)},
        {"unterminated.stl", good.substr(0, good.size() / 2)}};
    for (const auto& [name, bytes] : cases) {
        const std::string path = write(name, bytes);
        EXPECT_THROW(readStl(path), InputError) << name;
    }
    EXPECT_THROW(readStl((dir_ / "missing.stl").string()), InputError);
    try {
        readStl(write("l.stl", badKeyword));
        FAIL();
    } catch (const InputError& e) {
        EXPECT_GT(e.where().line, 1);  // ASCII errors name the line
    }
}

TEST_F(StlTest, DrawFileStlErrorsNameTheCommand) {
    CaseBuilder b(0.1, Vec3(0, 0, 0), Vec3(1, 1, 1));
    CmdDrawFileStl stl;
    stl.file = "does_not_exist.stl";
    b.c.dir = dir_.string();
    b.bound(0).add(stl, 12);
    try {
        b.run();
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().line, 12);
        EXPECT_EQ(e.element(), "<drawfilestl>");
        EXPECT_NE(e.problem().find("does_not_exist.stl"), std::string::npos);
    }
}

TEST_F(StlTest, RelativePathAndTransforms) {
    // Unit cube [0, 1]^3 scaled by 0.5 and moved by 0.1: same particles as the box [0.1, 0.6]^3.
    write("unit.stl", ascii(cubeTriangles(Vec3(0, 0, 0), Vec3(1, 1, 1))));
    CaseBuilder b(0.1, Vec3(-0.5, -0.5, -0.5), Vec3(1, 1, 1));
    b.c.dir = dir_.string();
    CmdDrawFileStl stl;
    stl.file = "unit.stl";
    stl.scale = Vec3(0.5, 0.5, 0.5);
    stl.move = Vec3(0.1, 0.1, 0.1);
    b.bound(0).add(stl);
    CaseBuilder box(0.1, Vec3(-0.5, -0.5, -0.5), Vec3(1, 1, 1));
    box.bound(0).box(Vec3(0.1, 0.1, 0.1), Vec3(0.5, 0.5, 0.5));
    EXPECT_EQ(b.run().particles.pos, box.run().particles.pos);
}

TEST(StlData, RepositoryCubeFile) {
    const std::string path = std::string(BLOCKSPH_SOURCE_DIR) + "/tests/data/stl/cube_ascii.stl";
    const StlMesh m = readStl(path);
    EXPECT_EQ(m.triangles.size(), 12u);
}

}  // namespace
}  // namespace blocksph::gencase
