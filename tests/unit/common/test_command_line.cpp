// Option values of the executables (common/CommandLine.h).
#include <gtest/gtest.h>

#include "common/CommandLine.h"
#include "common/InputError.h"

namespace blocksph {
namespace {

TEST(CommandLine, PositiveNumbers) {
    EXPECT_DOUBLE_EQ(parsePositiveOption("--dp", "0.005"), 0.005);
    EXPECT_DOUBLE_EQ(parsePositiveOption("--tmax", "1e-3"), 1e-3);
    for (const char* bad : {"", "0", "-1", "abc", "1.2.3", "0.5s", "inf", "nan"}) {
        EXPECT_THROW(parsePositiveOption("--dp", bad), InputError) << bad;
    }
    try {
        parsePositiveOption("--tout", "x");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.element(), "option --tout");
        EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos);
    }
}

TEST(CommandLine, Counts) {
    EXPECT_EQ(parseCountOption("--threads", "2"), 2);
    for (const char* bad : {"", "0", "-3", "1.5", "two", "2x"}) {
        EXPECT_THROW(parseCountOption("--threads", bad), InputError) << bad;
    }
}

}  // namespace
}  // namespace blocksph
