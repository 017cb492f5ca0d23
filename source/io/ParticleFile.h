#pragma once
// The BlockSPH particle file (.bsp): a documented little-endian binary format with a magic,
// version, byte-order mark, counts, the particle arrays and a checksum (doc/file-formats.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/ParticleSet.h"

namespace blocksph::io {

/// Format version written by writeParticleFile and the only one readParticleFile accepts.
inline constexpr std::uint32_t kParticleFileVersion = 1;

/// Writes atomically (temporary name, then rename). Throws std::invalid_argument when the arrays
/// of particles do not all have particles.size() entries, std::runtime_error when writing fails.
void writeParticleFile(const std::string& path, const ParticleSet& particles);

/// Throws InputError naming the file for a missing, truncated or corrupt file (bad magic, wrong
/// version or byte order, counts that do not match the size, checksum mismatch).
ParticleSet readParticleFile(const std::string& path);

/// The file's checksum: FNV-1a 64 (offset basis 0xcbf29ce484222325, prime 0x100000001b3) over
/// bytes, continued from hash (pass the previous result to checksum a file piece by piece).
inline constexpr std::uint64_t kFnv1a64OffsetBasis = 0xcbf29ce484222325ULL;
std::uint64_t fnv1a64(const void* bytes, std::size_t size,
                      std::uint64_t hash = kFnv1a64OffsetBasis);

}  // namespace blocksph::io
