// VTK XML PolyData writer: the XML head parsed back with TinyXML-2, every appended block found at
// its declared offset with the right byte count and values, blocks contiguous, file well ended.
// (tests/validation/check_vtk.py loads the same kind of files with the real VTK library.)
#include <gtest/gtest.h>

#include <tinyxml2.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "io/VtkWriter.h"

namespace blocksph::io {
namespace {

namespace fs = std::filesystem;

std::string testPath(const std::string& name) {
    const fs::path dir = fs::path(BLOCKSPH_BINARY_DIR) / "test_io_files";
    fs::create_directories(dir);
    return (dir / name).string();
}

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

struct ParsedArray {
    std::string section;  // PointData, CellData, Points, Verts, Lines, Polys
    std::string type;
    int components = 0;
    std::vector<char> bytes;
};

/// A .vtp parsed independently of the writer: the attributes of the Piece and each DataArray
/// (keyed "Section/Name") with its appended bytes.
struct ParsedVtp {
    std::map<std::string, std::string> fileAttributes;
    std::map<std::string, long long> pieceCounts;
    std::map<std::string, ParsedArray> arrays;
};

ParsedVtp parseVtp(const std::string& path) {
    const std::string text = readText(path);
    const std::string marker = "<AppendedData encoding=\"raw\">";
    const std::size_t markerAt = text.find(marker);
    EXPECT_NE(markerAt, std::string::npos);
    const std::size_t underscore = text.find('_', markerAt + marker.size());
    EXPECT_NE(underscore, std::string::npos);
    // Only whitespace may separate the tag and the '_' that starts the data.
    for (std::size_t i = markerAt + marker.size(); i < underscore; ++i) {
        EXPECT_TRUE(text[i] == ' ' || text[i] == '\n') << "offset " << i;
    }
    const std::size_t base = underscore + 1;
    const std::string head = text.substr(0, underscore) + "</AppendedData></VTKFile>";
    tinyxml2::XMLDocument doc;
    EXPECT_EQ(doc.Parse(head.c_str()), tinyxml2::XML_SUCCESS) << head;
    ParsedVtp out;
    const tinyxml2::XMLElement* file = doc.FirstChildElement("VTKFile");
    if (file == nullptr) {
        ADD_FAILURE() << "no VTKFile";
        return out;
    }
    for (auto* a = file->FirstAttribute(); a != nullptr; a = a->Next()) {
        out.fileAttributes[a->Name()] = a->Value();
    }
    const tinyxml2::XMLElement* piece =
        file->FirstChildElement("PolyData")->FirstChildElement("Piece");
    for (auto* a = piece->FirstAttribute(); a != nullptr; a = a->Next()) {
        out.pieceCounts[a->Name()] = std::stoll(a->Value());
    }
    std::vector<std::pair<std::uint64_t, std::uint64_t>> blocks;  // offset, byte count
    for (auto* section = piece->FirstChildElement(); section != nullptr;
         section = section->NextSiblingElement()) {
        for (auto* da = section->FirstChildElement("DataArray"); da != nullptr;
             da = da->NextSiblingElement("DataArray")) {
            EXPECT_STREQ(da->Attribute("format"), "appended");
            ParsedArray arr;
            arr.section = section->Name();
            arr.type = da->Attribute("type");
            arr.components = da->IntAttribute("NumberOfComponents", 1);
            const std::uint64_t offset = da->Unsigned64Attribute("offset");
            std::uint64_t count = 0;
            EXPECT_LE(base + offset + 8, text.size());
            std::memcpy(&count, text.data() + base + offset, 8);
            EXPECT_LE(base + offset + 8 + count, text.size());
            arr.bytes.assign(text.data() + base + offset + 8,
                             text.data() + base + offset + 8 + count);
            blocks.emplace_back(offset, count);
            out.arrays[arr.section + "/" + da->Attribute("Name")] = std::move(arr);
        }
    }
    // Blocks are back to back from offset 0, and the closing tags follow the last one exactly.
    std::sort(blocks.begin(), blocks.end());
    std::uint64_t expectedOffset = 0;
    for (const auto& [offset, count] : blocks) {
        EXPECT_EQ(offset, expectedOffset);
        expectedOffset = offset + 8 + count;
    }
    EXPECT_EQ(text.substr(base + expectedOffset), "\n  </AppendedData>\n</VTKFile>\n");
    return out;
}

template <class T>
std::vector<T> values(const ParsedArray& a) {
    EXPECT_EQ(a.bytes.size() % sizeof(T), 0u);
    std::vector<T> v(a.bytes.size() / sizeof(T));
    if (!v.empty())
        std::memcpy(v.data(), a.bytes.data(), a.bytes.size());
    return v;
}

ParticleSet sampleParticles(std::size_t n) {
    ParticleSet p;
    p.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto f = static_cast<float>(i);
        p.id[i] = static_cast<std::uint32_t>(100 + i);
        p.type[i] = static_cast<ParticleType>(i % 4);
        p.mk[i] = static_cast<std::uint16_t>(10 + i % 3);
        p.pos[i] = Vec3(0.1 * static_cast<double>(i), 1e-3, -2.0 * static_cast<double>(i));
        p.vel[i] = Vec3f(f, -f, 0.5f * f);
        p.rhop[i] = 1000.0f + f;
        p.mass[i] = 0.25f * f;
        p.normalGeometric[i] = Vec3f(1, 0, 0);
        p.normalEstimated[i] = Vec3f(0, 0, f);
        p.surfaceOffset[i] = 0.25f * f;
    }
    return p;
}

TEST(VtkWriter, ParticlesHaveTheStandardArraysOfTheKeptSubset) {
    const std::string path = testPath("particles.vtp");
    const ParticleSet p = sampleParticles(7);
    const std::vector<bool> keep = {true, false, true, true, false, false, true};
    const std::vector<std::size_t> kept = {0, 2, 3, 6};
    writeParticlesVtp(path, p, keep);
    const ParsedVtp v = parseVtp(path);
    EXPECT_EQ(v.fileAttributes.at("type"), "PolyData");
    EXPECT_EQ(v.fileAttributes.at("header_type"), "UInt64");
    EXPECT_EQ(v.fileAttributes.at("byte_order"), "LittleEndian");
    EXPECT_EQ(v.pieceCounts.at("NumberOfPoints"), 4);
    EXPECT_EQ(v.pieceCounts.at("NumberOfVerts"), 4);
    EXPECT_EQ(v.pieceCounts.at("NumberOfLines"), 0);
    EXPECT_EQ(v.pieceCounts.at("NumberOfPolys"), 0);

    const std::map<std::string, std::pair<std::string, int>> expectedTypes = {
        {"PointData/Idp", {"UInt32", 1}},        {"PointData/Type", {"UInt8", 1}},
        {"PointData/Mk", {"UInt16", 1}},         {"PointData/Vel", {"Float32", 3}},
        {"PointData/Rhop", {"Float32", 1}},      {"PointData/Normal", {"Float32", 3}},
        {"PointData/NormalEst", {"Float32", 3}}, {"PointData/Mass", {"Float32", 1}},
        {"PointData/SurfaceOffset", {"Float32", 1}},
        {"Points/Points", {"Float64", 3}},       {"Verts/connectivity", {"Int64", 1}},
        {"Verts/offsets", {"Int64", 1}}};
    EXPECT_EQ(v.arrays.size(), expectedTypes.size());
    for (const auto& [key, typeAndComponents] : expectedTypes) {
        ASSERT_EQ(v.arrays.count(key), 1u) << key;
        EXPECT_EQ(v.arrays.at(key).type, typeAndComponents.first) << key;
        EXPECT_EQ(v.arrays.at(key).components, typeAndComponents.second) << key;
    }
    const auto idp = values<std::uint32_t>(v.arrays.at("PointData/Idp"));
    const auto type = values<std::uint8_t>(v.arrays.at("PointData/Type"));
    const auto mk = values<std::uint16_t>(v.arrays.at("PointData/Mk"));
    const auto vel = values<float>(v.arrays.at("PointData/Vel"));
    const auto rhop = values<float>(v.arrays.at("PointData/Rhop"));
    const auto mass = values<float>(v.arrays.at("PointData/Mass"));
    const auto offset = values<float>(v.arrays.at("PointData/SurfaceOffset"));
    const auto normalEst = values<float>(v.arrays.at("PointData/NormalEst"));
    const auto points = values<double>(v.arrays.at("Points/Points"));
    const auto conn = values<std::int64_t>(v.arrays.at("Verts/connectivity"));
    const auto offsets = values<std::int64_t>(v.arrays.at("Verts/offsets"));
    ASSERT_EQ(idp.size(), 4u);
    ASSERT_EQ(points.size(), 12u);
    ASSERT_EQ(vel.size(), 12u);
    for (std::size_t j = 0; j < kept.size(); ++j) {
        const std::size_t i = kept[j];
        EXPECT_EQ(idp[j], p.id[i]);
        EXPECT_EQ(type[j], static_cast<std::uint8_t>(p.type[i]));
        EXPECT_EQ(mk[j], p.mk[i]);
        EXPECT_EQ(rhop[j], p.rhop[i]);
        EXPECT_EQ(mass[j], p.mass[i]);
        for (int d = 0; d < 3; ++d) {
            EXPECT_EQ(points[3 * j + d], p.pos[i][d]);
            EXPECT_EQ(vel[3 * j + d], p.vel[i][d]);
            EXPECT_EQ(normalEst[3 * j + d], p.normalEstimated[i][d]);
            EXPECT_EQ(offset[j], p.surfaceOffset[i]);
        }
        EXPECT_EQ(conn[j], static_cast<std::int64_t>(j));
        EXPECT_EQ(offsets[j], static_cast<std::int64_t>(j + 1));
    }
}

TEST(VtkWriter, EmptyPointSetGivesAValidFile) {
    const std::string path = testPath("empty.vtp");
    writeParticlesVtp(path, ParticleSet{}, {});
    const ParsedVtp v = parseVtp(path);
    EXPECT_EQ(v.pieceCounts.at("NumberOfPoints"), 0);
    EXPECT_EQ(v.arrays.size(), 12u);
    for (const auto& [key, a] : v.arrays)
        EXPECT_TRUE(a.bytes.empty()) << key;
}

TEST(VtkWriter, GenericPointArraysKeepTheirTypes) {
    const std::string path = testPath("generic.vtp");
    const std::vector<Vec3> pts = {Vec3(1, 2, 3), Vec3(4, 5, 6)};
    std::vector<VtkArray> arrays;
    arrays.push_back({"d", 1, std::vector<double>{1.5, -2.5}});
    arrays.push_back({"i", 1, std::vector<std::int32_t>{-7, 9}});
    arrays.push_back({"a&b<c>", 3, std::vector<float>{1, 2, 3, 4, 5, 6}});
    writeVtpPoints(path, pts, arrays);
    const ParsedVtp v = parseVtp(path);
    EXPECT_EQ(v.arrays.at("PointData/d").type, "Float64");
    EXPECT_EQ(values<double>(v.arrays.at("PointData/d")), (std::vector<double>{1.5, -2.5}));
    EXPECT_EQ(v.arrays.at("PointData/i").type, "Int32");
    EXPECT_EQ(values<std::int32_t>(v.arrays.at("PointData/i")), (std::vector<std::int32_t>{-7, 9}));
    EXPECT_EQ(v.arrays.at("PointData/a&b<c>").components, 3);  // name escaped in XML
}

TEST(VtkWriter, RejectsArraysOfTheWrongSize) {
    const std::string path = testPath("wrong_size.vtp");
    fs::remove(path);
    std::vector<VtkArray> arrays;
    arrays.push_back({"v", 3, std::vector<float>{1, 2, 3, 4}});
    EXPECT_THROW(writeVtpPoints(path, {Vec3::Zero(), Vec3::Ones()}, arrays), std::invalid_argument);
    EXPECT_THROW(writeParticlesVtp(path, sampleParticles(3), {true}), std::invalid_argument);
    EXPECT_FALSE(fs::exists(path));
}

TEST(VtkWriter, MeshHasLinesPolysAndCellMk) {
    const std::string path = testPath("mesh.vtp");
    const std::vector<Vec3> pts = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
    writeVtpMesh(path, pts, {{0, 1}, {1, 2}}, {{0, 1, 2}, {0, 2, 3}, {1, 2, 3}}, {5, 6, 7, 8, 9});
    const ParsedVtp v = parseVtp(path);
    EXPECT_EQ(v.pieceCounts.at("NumberOfPoints"), 4);
    EXPECT_EQ(v.pieceCounts.at("NumberOfVerts"), 0);
    EXPECT_EQ(v.pieceCounts.at("NumberOfLines"), 2);
    EXPECT_EQ(v.pieceCounts.at("NumberOfPolys"), 3);
    EXPECT_EQ(values<std::int64_t>(v.arrays.at("Lines/connectivity")),
              (std::vector<std::int64_t>{0, 1, 1, 2}));
    EXPECT_EQ(values<std::int64_t>(v.arrays.at("Lines/offsets")),
              (std::vector<std::int64_t>{2, 4}));
    EXPECT_EQ(values<std::int64_t>(v.arrays.at("Polys/connectivity")),
              (std::vector<std::int64_t>{0, 1, 2, 0, 2, 3, 1, 2, 3}));
    EXPECT_EQ(values<std::int64_t>(v.arrays.at("Polys/offsets")),
              (std::vector<std::int64_t>{3, 6, 9}));
    EXPECT_EQ(v.arrays.at("CellData/Mk").type, "Int32");
    EXPECT_EQ(values<std::int32_t>(v.arrays.at("CellData/Mk")),
              (std::vector<std::int32_t>{5, 6, 7, 8, 9}));
}

TEST(VtkWriter, MeshRejectsBadIndicesAndMkCount) {
    const std::string path = testPath("bad_mesh.vtp");
    const std::vector<Vec3> pts = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    EXPECT_THROW(writeVtpMesh(path, pts, {{0, 3}}, {}, {1}), std::invalid_argument);
    EXPECT_THROW(writeVtpMesh(path, pts, {}, {{0, 1, -1}}, {1}), std::invalid_argument);
    EXPECT_THROW(writeVtpMesh(path, pts, {{0, 1}}, {{0, 1, 2}}, {1}), std::invalid_argument);
}

TEST(VtkWriter, PvdIsRewrittenValidOnEveryAdd) {
    const std::string path = testPath("series.pvd");
    PvdWriter pvd(path);
    const std::vector<double> times = {0.0, 0.1, 1.0 / 3.0};
    const std::vector<std::string> files = {"part_0000.vtp", "part_0001.vtp", "a&b.vtp"};
    for (std::size_t k = 0; k < times.size(); ++k) {
        pvd.add(times[k], files[k]);
        tinyxml2::XMLDocument doc;
        ASSERT_EQ(doc.LoadFile(path.c_str()), tinyxml2::XML_SUCCESS);
        const auto* file = doc.FirstChildElement("VTKFile");
        ASSERT_NE(file, nullptr);
        EXPECT_STREQ(file->Attribute("type"), "Collection");
        std::size_t count = 0;
        for (auto* ds = file->FirstChildElement("Collection")->FirstChildElement("DataSet");
             ds != nullptr; ds = ds->NextSiblingElement("DataSet"), ++count) {
            ASSERT_LE(count, k);
            EXPECT_EQ(std::stod(ds->Attribute("timestep")), times[count]);  // round-trips exactly
            EXPECT_EQ(ds->Attribute("file"), files[count]);
        }
        EXPECT_EQ(count, k + 1);
    }
    EXPECT_THROW(pvd.add(std::numeric_limits<double>::quiet_NaN(), "x.vtp"), std::invalid_argument);
}

}  // namespace
}  // namespace blocksph::io
