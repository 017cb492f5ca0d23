// Helpers of the case model: printable names, TimeSeries3, number parsing.
#include <gtest/gtest.h>

#include <cstring>

#include "casedef/CaseDef.h"
#include "casedef/XmlReader.h"

namespace blocksph::casedef {
namespace {

TEST(CaseDefNames, EveryEnumHasAPrintableName) {
    EXPECT_STREQ(toString(RhopGradient::WaterColumn), "water-column");
    EXPECT_STREQ(toString(DrawMode::Face), "face");
    EXPECT_STREQ(toString(FillMode::Border), "border");
    EXPECT_STREQ(toString(NormalSide::Inward), "inward");
    EXPECT_STREQ(toString(WaveOrder::Second), "second");
    EXPECT_STREQ(toString(GaugeKind::MaxZ), "maxz");
    EXPECT_STREQ(toString(DomainBound::Mode::DefaultPercent), "default-percent");
}

TEST(TimeSeries3, PiecewiseLinearAndConstantOutside) {
    TimeSeries3 s;
    s.time = {1, 2, 4};
    s.value = {Vec3(0, 0, 0), Vec3(2, -2, 4), Vec3(6, 0, 0)};
    EXPECT_EQ(s.at(0), Vec3(0, 0, 0));
    EXPECT_EQ(s.at(1.5), Vec3(1, -1, 2));
    EXPECT_EQ(s.at(2), Vec3(2, -2, 4));
    EXPECT_EQ(s.at(3), Vec3(4, -1, 2));
    EXPECT_EQ(s.at(10), Vec3(6, 0, 0));
    EXPECT_EQ(TimeSeries3{}.at(1), Vec3::Zero());
}

TEST(ParseNumber, WholeStringMustBeANumber) {
    EXPECT_EQ(*parseNumber("1e-3"), 1e-3);
    EXPECT_EQ(*parseNumber(" -2.5 "), -2.5);
    EXPECT_FALSE(parseNumber("abc"));
    EXPECT_FALSE(parseNumber("1.2.3"));
    EXPECT_FALSE(parseNumber(""));
    EXPECT_FALSE(parseNumber("1e400"));
    EXPECT_FALSE(parseNumber("nan"));
    EXPECT_FALSE(parseNumber("0x10"));
    EXPECT_EQ(*parseInteger("42"), 42);
    EXPECT_FALSE(parseInteger("2.0"));
    EXPECT_EQ(*parseBoolean("true"), true);
    EXPECT_EQ(*parseBoolean("0"), false);
    EXPECT_FALSE(parseBoolean("yes"));
    EXPECT_EQ(splitFlags("bottom | left|right"),
              (std::vector<std::string>{"bottom", "left", "right"}));
}

}  // namespace
}  // namespace blocksph::casedef
