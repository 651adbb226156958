#pragma once
// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, initial value and final xor 0xFFFFFFFF; the
// checksum of zlib and PNG): crc32("123456789") = 0xCBF43926.
#include <cstddef>
#include <cstdint>
#include <string>

namespace dem2d {

// The checksum of `n` bytes continuing from an earlier `crc` (0 to start): crc32(a + b) =
// crc32_update(crc32(a), b).
std::uint32_t crc32_update(std::uint32_t crc, const void* data, std::size_t n);
inline std::uint32_t crc32(const std::string& bytes) { return crc32_update(0, bytes.data(), bytes.size()); }

}  // namespace dem2d
