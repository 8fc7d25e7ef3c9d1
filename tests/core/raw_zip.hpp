#pragma once
// Zip archives written byte by byte (APPNOTE.TXT 4.3), their headers free to lie: for tests
// of readers that must refuse them.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sartor::test {

inline std::uint32_t crc32(std::string_view bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const unsigned char b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

inline void put(std::string& out, std::uint64_t value, int nBytes) {  // little-endian
  for (int i = 0; i < nBytes; ++i) out += char((value >> (8 * i)) & 0xFF);
}

struct RawEntry {
  std::string name;
  std::string data;                ///< the bytes in the file, as they are
  std::uint16_t method = 0;        ///< 0 stored, 8 deflated
  std::uint64_t declaredSize = 0;  ///< the uncompressed size both headers declare
  std::uint16_t flags = 0;         ///< general purpose bits: 1 = encrypted
};

/// Local headers and data, the central directory and the end record. With `zip64`, the sizes
/// go in each header's ZIP64 extra field and the archive ends with the ZIP64 end record and its
/// locator before the classic end record.
inline std::string rawZip(const std::vector<RawEntry>& entries, bool zip64 = false) {
  std::string out, central;
  for (const auto& e : entries) {
    const std::uint64_t offset = out.size();
    std::string extra;
    if (zip64) {
      put(extra, 0x0001, 2), put(extra, 16, 2), put(extra, e.declaredSize, 8), put(extra, e.data.size(), 8);
    }
    // The fields both headers share, from "version needed" to "extra field length".
    auto common = [&](std::string& to) {
      put(to, zip64 ? 45 : 20, 2), put(to, e.flags, 2), put(to, e.method, 2);
      put(to, 0, 2), put(to, 0x21, 2);  // 1980-01-01 00:00
      put(to, crc32(e.data), 4);
      put(to, zip64 ? 0xFFFFFFFF : e.data.size(), 4), put(to, zip64 ? 0xFFFFFFFF : e.declaredSize, 4);
      put(to, e.name.size(), 2), put(to, extra.size(), 2);
    };
    put(out, 0x04034b50, 4), common(out), out += e.name, out += extra, out += e.data;
    put(central, 0x02014b50, 4), put(central, zip64 ? 45 : 20, 2), common(central);
    put(central, 0, 2), put(central, 0, 2), put(central, 0, 2), put(central, 0, 4);  // comment, disk, attributes
    put(central, offset, 4), central += e.name, central += extra;
  }
  const std::uint64_t centralOffset = out.size();
  out += central;
  if (zip64) {
    const std::uint64_t recordOffset = out.size();
    put(out, 0x06064b50, 4), put(out, 44, 8), put(out, 45, 2), put(out, 45, 2), put(out, 0, 4), put(out, 0, 4);
    put(out, entries.size(), 8), put(out, entries.size(), 8), put(out, central.size(), 8), put(out, centralOffset, 8);
    put(out, 0x07064b50, 4), put(out, 0, 4), put(out, recordOffset, 8), put(out, 1, 4);
  }
  put(out, 0x06054b50, 4), put(out, 0, 2), put(out, 0, 2), put(out, entries.size(), 2), put(out, entries.size(), 2);
  put(out, central.size(), 4), put(out, centralOffset, 4), put(out, 0, 2);
  return out;
}

}  // namespace sartor::test
