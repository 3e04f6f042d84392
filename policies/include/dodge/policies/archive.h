// Checks of a policy archive's bytes before anything interprets them: a TorchScript .pt is a zip
// archive, and LibTorch reads its members without checking their CRC-32, so that a damaged copy
// would load and fly differently. Also the SHA-256 that results headers record per archive.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace dodge {

// The SHA-256 of `bytes` (FIPS 180-4), as 64 lowercase hex digits.
std::string Sha256Hex(std::string_view bytes);
// The CRC-32 of `bytes` (the zip format's: polynomial 0xEDB88320, reflected).
uint32_t Crc32(std::string_view bytes);

// Reads `file` and checks it as a zip archive: its end record and central directory, every
// member's local header, and every member's data (stored or deflated) against its size and
// CRC-32. Throws InputError naming the file (and the member: "FILE: member archive/data/3 is
// damaged (...)"). Returns the SHA-256 of the whole file.
std::string CheckZipArchive(const std::string& file);

}  // namespace dodge
