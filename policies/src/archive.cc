#include "dodge/policies/archive.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "dodge/physics/errors.h"

namespace dodge {

namespace {

uint32_t RotateRight(uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

std::string Hex32(uint32_t v) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08x", v);
  return text;
}

// Little-endian fields of the zip records, bounds checked by the caller.
uint16_t U16(const std::string& b, size_t at) {
  return static_cast<uint16_t>(static_cast<uint8_t>(b[at]) |
                               static_cast<uint16_t>(static_cast<uint8_t>(b[at + 1]) << 8));
}
uint32_t U32(const std::string& b, size_t at) {
  return static_cast<uint32_t>(U16(b, at)) | (static_cast<uint32_t>(U16(b, at + 2)) << 16);
}
uint64_t U64(const std::string& b, size_t at) {
  return static_cast<uint64_t>(U32(b, at)) | (static_cast<uint64_t>(U32(b, at + 4)) << 32);
}

constexpr uint32_t kEndRecord = 0x06054b50, kEnd64Record = 0x06064b50, kEnd64Locator = 0x07064b50,
                   kCentral = 0x02014b50, kLocal = 0x04034b50;

// Inflates a deflated member's data: its size and CRC-32; false when it does not inflate to its
// end.
bool Inflate(std::string_view data, uint64_t* size, uint32_t* crc) {
  z_stream z{};
  if (inflateInit2(&z, -MAX_WBITS) != Z_OK) return false;
  std::array<unsigned char, 1 << 16> out;
  const char* next = data.data();
  size_t left = data.size();
  uLong c = crc32(0L, Z_NULL, 0);
  uint64_t n = 0;
  int rc = Z_OK;
  while (true) {
    if (z.avail_in == 0 && left > 0) {
      const size_t chunk = std::min<size_t>(left, size_t{1} << 30);
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(next));
      z.avail_in = static_cast<uInt>(chunk);
      next += chunk;
      left -= chunk;
    }
    z.next_out = out.data();
    z.avail_out = static_cast<uInt>(out.size());
    rc = inflate(&z, Z_NO_FLUSH);
    const uInt produced = static_cast<uInt>(out.size()) - z.avail_out;
    c = crc32(c, out.data(), produced);
    n += produced;
    if (rc == Z_STREAM_END || (rc != Z_OK && rc != Z_BUF_ERROR)) break;
    if (rc == Z_BUF_ERROR && z.avail_in == 0 && left == 0) break;  // the data ended early
  }
  inflateEnd(&z);
  *size = n;
  *crc = static_cast<uint32_t>(c);
  return rc == Z_STREAM_END;
}

}  // namespace

uint32_t Crc32(std::string_view bytes) {
  uLong c = crc32(0L, Z_NULL, 0);
  for (size_t at = 0; at < bytes.size();) {
    const uInt chunk = static_cast<uInt>(std::min<size_t>(bytes.size() - at, 1u << 30));
    c = crc32(c, reinterpret_cast<const Bytef*>(bytes.data() + at), chunk);
    at += chunk;
  }
  return static_cast<uint32_t>(c);
}

std::string Sha256Hex(std::string_view bytes) {
  static constexpr uint32_t k[64] = {
      0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
      0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
      0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
      0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
      0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
      0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
      0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
      0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
      0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
      0xc67178f2};
  uint32_t h[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                   0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  auto block = [&](const unsigned char* p) {
    uint32_t w[64];
    for (int t = 0; t < 16; ++t)
      w[t] = (static_cast<uint32_t>(p[4 * t]) << 24) | (static_cast<uint32_t>(p[4 * t + 1]) << 16) |
             (static_cast<uint32_t>(p[4 * t + 2]) << 8) | static_cast<uint32_t>(p[4 * t + 3]);
    for (int t = 16; t < 64; ++t) {
      const uint32_t s0 = RotateRight(w[t - 15], 7) ^ RotateRight(w[t - 15], 18) ^ (w[t - 15] >> 3);
      const uint32_t s1 = RotateRight(w[t - 2], 17) ^ RotateRight(w[t - 2], 19) ^ (w[t - 2] >> 10);
      w[t] = w[t - 16] + s0 + w[t - 7] + s1;
    }
    uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
    for (int t = 0; t < 64; ++t) {
      const uint32_t t1 = hh + (RotateRight(e, 6) ^ RotateRight(e, 11) ^ RotateRight(e, 25)) +
                          ((e & f) ^ (~e & g)) + k[t] + w[t];
      const uint32_t t2 = (RotateRight(a, 2) ^ RotateRight(a, 13) ^ RotateRight(a, 22)) +
                          ((a & b) ^ (a & c) ^ (b & c));
      hh = g;
      g = f;
      f = e;
      e = d + t1;
      d = c;
      c = b;
      b = a;
      a = t1 + t2;
    }
    h[0] += a;
    h[1] += b;
    h[2] += c;
    h[3] += d;
    h[4] += e;
    h[5] += f;
    h[6] += g;
    h[7] += hh;
  };
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const size_t whole = bytes.size() / 64 * 64;
  for (size_t at = 0; at < whole; at += 64) block(data + at);
  // The padding: 0x80, zeros, the length in bits (big-endian), to a multiple of 64 bytes.
  unsigned char tail[128] = {};
  const size_t rest = bytes.size() - whole;
  for (size_t i = 0; i < rest; ++i) tail[i] = data[whole + i];
  tail[rest] = 0x80;
  const size_t tail_size = rest + 1 + 8 <= 64 ? 64 : 128;
  const uint64_t bits = static_cast<uint64_t>(bytes.size()) * 8;
  for (int i = 0; i < 8; ++i)
    tail[tail_size - 1 - static_cast<size_t>(i)] = static_cast<unsigned char>(bits >> (8 * i));
  for (size_t at = 0; at < tail_size; at += 64) block(tail + at);
  std::string hex;
  for (uint32_t v : h) {
    char word[9];
    std::snprintf(word, sizeof word, "%08x", v);
    hex += word;
  }
  return hex;
}

std::string CheckZipArchive(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot be read");
  const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string not_zip = file + ": not a TorchScript archive LibTorch can load: ";
  // The end of central directory record: the last signature within its 22 bytes + a comment of
  // at most 65535 bytes from the end.
  if (b.size() < 22)
    throw InputError(not_zip + "no zip end record (" + std::to_string(b.size()) +
                     " bytes: truncated, or not a zip file)");
  size_t end = std::string::npos;
  const size_t lowest = b.size() > 22 + 65535 ? b.size() - 22 - 65535 : 0;
  for (size_t at = b.size() - 22 + 1; at-- > lowest;) {
    if (U32(b, at) == kEndRecord && at + 22 + U16(b, at + 20) == b.size()) {
      end = at;
      break;
    }
  }
  if (end == std::string::npos)
    throw InputError(not_zip +
                     "no zip end record at its end (the archive is truncated, or not a zip file)");
  uint64_t count = U16(b, end + 10);
  uint64_t directory_size = U32(b, end + 12);
  uint64_t directory_at = U32(b, end + 16);
  if (end >= 20 && U32(b, end - 20) == kEnd64Locator) {  // zip64: the counts are in its record
    const uint64_t at64 = U64(b, end - 20 + 8);
    if (at64 + 56 > end || U32(b, static_cast<size_t>(at64)) != kEnd64Record)
      throw InputError(file + ": the zip64 end record is damaged or missing (truncated archive?)");
    count = U64(b, static_cast<size_t>(at64) + 32);
    directory_size = U64(b, static_cast<size_t>(at64) + 40);
    directory_at = U64(b, static_cast<size_t>(at64) + 48);
  }
  if (directory_at > b.size() || directory_size > b.size() - directory_at)
    throw InputError(file + ": the zip central directory lies outside the file (" +
                     std::to_string(b.size()) + " bytes): the archive is truncated or damaged");
  size_t at = static_cast<size_t>(directory_at);
  const size_t directory_end = at + static_cast<size_t>(directory_size);
  for (uint64_t i = 0; i < count; ++i) {
    if (at + 46 > directory_end || U32(b, at) != kCentral)
      throw InputError(file + ": the zip central directory is damaged at entry " +
                       std::to_string(i + 1) + " of " + std::to_string(count));
    const uint16_t method = U16(b, at + 10);
    const uint32_t crc = U32(b, at + 16);
    uint64_t packed = U32(b, at + 20), size = U32(b, at + 24);
    const size_t name_size = U16(b, at + 28), extra_size = U16(b, at + 30),
                 comment_size = U16(b, at + 32);
    uint64_t local = U32(b, at + 42);
    if (at + 46 + name_size + extra_size + comment_size > directory_end)
      throw InputError(file + ": the zip central directory is damaged at entry " +
                       std::to_string(i + 1) + " of " + std::to_string(count));
    const std::string name = b.substr(at + 46, name_size);
    const std::string member = file + ": member " + name;
    // Sizes and offset of 0xffffffff are in the zip64 extra field, in this order.
    for (size_t x = at + 46 + name_size; x + 4 <= at + 46 + name_size + extra_size;) {
      const uint16_t id = U16(b, x), n = U16(b, x + 2);
      if (id == 0x0001) {
        size_t y = x + 4;
        auto next = [&](uint64_t* v) {
          if (*v != 0xffffffffu) return;
          if (y + 8 > x + 4 + n) throw InputError(member + ": damaged zip64 field");
          *v = U64(b, y);
          y += 8;
        };
        next(&size);
        next(&packed);
        next(&local);
      }
      x += 4 + n;
    }
    at += 46 + name_size + extra_size + comment_size;
    if (local + 30 > b.size() || U32(b, static_cast<size_t>(local)) != kLocal)
      throw InputError(member + " is damaged (its local header is missing at byte " +
                       std::to_string(local) + "; truncated archive?)");
    const size_t data_at = static_cast<size_t>(local) + 30 +
                           U16(b, static_cast<size_t>(local) + 26) +
                           U16(b, static_cast<size_t>(local) + 28);
    if (data_at > b.size() || packed > b.size() - data_at)
      throw InputError(member + " is damaged (its " + std::to_string(packed) +
                       " bytes run past the end of the file: the archive is truncated)");
    const std::string_view data(b.data() + data_at, static_cast<size_t>(packed));
    uint32_t found = 0;
    uint64_t found_size = 0;
    if (method == 0) {
      found = Crc32(data);
      found_size = packed;
    } else if (method == 8) {
      if (!Inflate(data, &found_size, &found))
        throw InputError(member + " is damaged (its deflated data does not inflate)");
    } else {
      throw InputError(member + " uses zip compression method " + std::to_string(method) +
                       "; dodgebench reads stored (0) and deflated (8) members");
    }
    if (found_size != size)
      throw InputError(member + " is damaged (size " + std::to_string(size) + " recorded, " +
                       std::to_string(found_size) + " found)");
    if (found != crc)
      throw InputError(member + " is damaged (CRC " + Hex32(crc) + " recorded, " + Hex32(found) +
                       " found)");
  }
  return Sha256Hex(b);
}

}  // namespace dodge
