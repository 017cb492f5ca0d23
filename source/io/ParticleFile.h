#pragma once
// The BlockSPH particle file (.bsp): a documented little-endian binary format with a magic,
// version, byte-order mark, counts, the particle arrays and a checksum (doc/file-formats.md).
#include <string>

#include "common/ParticleSet.h"

namespace blocksph::io {

/// Writes atomically (temporary name, then rename).
void writeParticleFile(const std::string& path, const ParticleSet& particles);

/// Throws InputError naming the file for a missing, truncated or corrupt file (bad magic, wrong
/// version or byte order, counts that do not match the size, checksum mismatch).
ParticleSet readParticleFile(const std::string& path);

}  // namespace blocksph::io
