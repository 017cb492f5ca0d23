#pragma once
// "No half-written output": every output file is written under a temporary name in the same
// folder and renamed into place only when complete (rename is atomic on POSIX file systems).
#include <functional>
#include <ostream>
#include <string>

namespace blocksph {

/// Calls write(stream) on a temporary file next to path, flushes and checks the stream, then
/// renames it to path. On any failure the temporary file is removed and std::runtime_error is
/// thrown with the path and the reason; path is left untouched.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                         bool binary = true);

}  // namespace blocksph
