#pragma once
// Helpers for the casedef tests: temporary case files, line lookup, error capture.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "casedef/CaseReader.h"
#include "common/InputError.h"

namespace blocksph::casedef::testing {

inline std::string dataDir() {
    return BLOCKSPH_SOURCE_DIR "/tests/data/casedef";
}
inline std::string sharedExamplesDir() {
    return BLOCKSPH_SOURCE_DIR "/../shared/data/dualsphysics-examples";
}

/// Folder for files the tests write (inside the build tree, one per test executable).
inline std::filesystem::path scratchDir() {
    const std::filesystem::path dir =
        std::filesystem::path(BLOCKSPH_BINARY_DIR) / "test_casedef_scratch";
    std::filesystem::create_directories(dir);
    return dir;
}

/// Writes text to scratch/name and returns the path.
inline std::string writeScratch(const std::string& name, const std::string& text) {
    const std::filesystem::path path = scratchDir() / name;
    std::ofstream(path) << text;
    return path.string();
}

/// 1-based line of the first occurrence of marker in text (0 if absent): the independent
/// reference for the line numbers in error messages.
inline int lineOf(const std::string& text, const std::string& marker) {
    const std::size_t at = text.find(marker);
    if (at == std::string::npos)
        return 0;
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

/// A small valid 2D case; the optional pieces are spliced in at fixed places.
struct CaseParts {
    std::string constants;  ///< children of <constantsdef>
    std::string definition =
        "<definition dp=\"0.01\">\n<pointmin x=\"0\" y=\"0\" z=\"0\" />\n"
        "<pointmax x=\"1\" y=\"0\" z=\"1\" />\n</definition>";
    std::string lists;  ///< <list> elements before <mainlist>
    std::string commands =
        "<setmkbound mk=\"0\" />\n<drawbox>\n<boxfill>solid</boxfill>\n"
        "<point x=\"0\" y=\"-1\" z=\"0\" />\n<size x=\"1\" y=\"2\" z=\"0.1\" />\n</drawbox>";
    std::string casedefExtra;  ///< floatings, properties, motion
    std::string special;       ///< children of <special> (omitted when empty)
    std::string parameters =
        "<parameter key=\"TimeMax\" value=\"1\" />\n<parameter key=\"TimeOut\" value=\"0.1\" />";
};

inline std::string makeCase(const CaseParts& p) {
    std::string s =
        "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<case>\n<casedef>\n<constantsdef>\n" +
        p.constants +
        "\n</constantsdef>\n<mkconfig boundcount=\"240\" fluidcount=\"9\" />\n"
        "<geometry>\n" +
        p.definition + "\n<commands>\n" + p.lists + "\n<mainlist>\n" + p.commands +
        "\n</mainlist>\n</commands>\n</geometry>\n" + p.casedefExtra +
        "\n</casedef>\n<execution>\n";
    if (!p.special.empty())
        s += "<special>\n" + p.special + "\n</special>\n";
    s += "<parameters>\n" + p.parameters + "\n</parameters>\n</execution>\n</case>\n";
    return s;
}

/// Runs readCase and returns the InputError it throws (nullopt if none).
inline std::optional<InputError> readError(const std::string& file) {
    try {
        readCase(file);
    } catch (const InputError& e) {
        return e;
    }
    return std::nullopt;
}

/// Checks the four things every error message must say.
inline void expectMessage(const InputError& e, const std::string& file, int line,
                          const std::string& element, const std::string& expectedPart) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file), std::string::npos) << msg;
    EXPECT_EQ(e.where().line, line) << msg;
    EXPECT_NE(msg.find(":" + std::to_string(line) + ":"), std::string::npos) << msg;
    EXPECT_NE(e.element().find(element), std::string::npos) << msg;
    EXPECT_NE(msg.find(expectedPart), std::string::npos) << msg;
}

}  // namespace blocksph::casedef::testing
