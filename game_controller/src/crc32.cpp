// CRC-32 (IEEE 802.3): reflected polynomial 0xEDB88320, initial value and final xor 0xFFFFFFFF.
// The same checksum as zlib's crc32() and PNG; crc32("123456789") == 0xCBF43926. Eight bytes at a
// time ("slicing by 8"), as replay checks every byte of the journal.

#include <fourlegs/game_controller/journal.hpp>

#include <array>

namespace fourlegs::game_controller {
namespace {

using Tables = std::array<std::array<uint32_t, 256>, 8>;

constexpr Tables make_tables() {
  Tables tables{};
  for (uint32_t byte = 0; byte < 256; ++byte) {
    uint32_t crc = byte;
    for (int bit = 0; bit < 8; ++bit) crc = (crc & 1u) ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
    tables[0][byte] = crc;
  }
  for (uint32_t byte = 0; byte < 256; ++byte) {
    for (size_t k = 1; k < 8; ++k) {
      const uint32_t previous = tables[k - 1][byte];
      tables[k][byte] = (previous >> 8) ^ tables[0][previous & 0xFFu];
    }
  }
  return tables;
}

constexpr Tables kTables = make_tables();

uint32_t byte_at(const char* p, size_t i) { return static_cast<uint8_t>(p[i]); }

}  // namespace

uint32_t crc32(std::string_view bytes) {
  uint32_t crc = 0xFFFFFFFFu;
  const char* p = bytes.data();
  size_t left = bytes.size();
  while (left >= 8) {
    const uint32_t low = crc ^ (byte_at(p, 0) | byte_at(p, 1) << 8 | byte_at(p, 2) << 16 | byte_at(p, 3) << 24);
    crc = kTables[7][low & 0xFFu] ^ kTables[6][(low >> 8) & 0xFFu] ^ kTables[5][(low >> 16) & 0xFFu] ^
          kTables[4][low >> 24] ^ kTables[3][byte_at(p, 4)] ^ kTables[2][byte_at(p, 5)] ^ kTables[1][byte_at(p, 6)] ^
          kTables[0][byte_at(p, 7)];
    p += 8;
    left -= 8;
  }
  for (; left > 0; --left, ++p) crc = kTables[0][(crc ^ static_cast<uint8_t>(*p)) & 0xFFu] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}

}  // namespace fourlegs::game_controller
