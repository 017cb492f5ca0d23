#pragma once
// Option-value parsing shared by the executables: a bad value is an InputError (exit code 2)
// naming the option, the value given and what is accepted.
#include <string>

namespace blocksph {

/// A finite number > 0 (the whole text must be the number).
double parsePositiveOption(const std::string& option, const std::string& text);

/// A whole number >= 1.
long long parseCountOption(const std::string& option, const std::string& text);

}  // namespace blocksph
