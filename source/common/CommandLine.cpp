#include "common/CommandLine.h"

#include <cmath>
#include <cstdlib>

#include "common/InputError.h"

namespace blocksph {

double parsePositiveOption(const std::string& option, const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !(v > 0) || !std::isfinite(v)) {
        throw InputError({}, "option " + option, "invalid value '" + text + "'", "a number > 0");
    }
    return v;
}

long long parseCountOption(const std::string& option, const std::string& text) {
    char* end = nullptr;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || v < 1) {
        throw InputError({}, "option " + option, "invalid value '" + text + "'",
                         "a whole number >= 1");
    }
    return v;
}

}  // namespace blocksph
