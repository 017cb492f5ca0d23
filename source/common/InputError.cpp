#include "common/InputError.h"

namespace blocksph {
namespace {

std::string formatMessage(const SourceLocation& where, const std::string& element,
                          const std::string& problem, const std::string& expected) {
    // Errors not tied to a file (command-line options) start with "error:" alone.
    std::string msg = where.file;
    if (!msg.empty() && where.line > 0)
        msg += ":" + std::to_string(where.line);
    msg += msg.empty() ? "error: " : ": error: ";
    if (!element.empty())
        msg += element + ": ";
    msg += problem;
    if (!expected.empty())
        msg += " (expected " + expected + ")";
    return msg;
}

}  // namespace

InputError::InputError(SourceLocation where, std::string element, std::string problem,
                       std::string expected)
    : std::runtime_error(formatMessage(where, element, problem, expected)),
      where_(std::move(where)),
      element_(std::move(element)),
      problem_(std::move(problem)),
      expected_(std::move(expected)) {}

}  // namespace blocksph
