#pragma once
// Little-endian fields of MCAP records (the specification's "Serialization" section): a writer
// that appends to a buffer and a bounds-checked reader that says what it could not read.

#include <fourlegs/record/mcap.hpp>

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <string_view>

namespace fourlegs::record::bytes {

// CRC-32 (ISO-HDLC, as zlib computes it) of `data`, continuing from `crc`.
uint32_t crc32(uint32_t crc, std::string_view data);

class Writer {
 public:
  explicit Writer(std::string& out) : out_(out) {}

  template <class Int>
  void integer(Int value) {
    for (size_t i = 0; i < sizeof(Int); ++i)
      out_.push_back(static_cast<char>((static_cast<uint64_t>(value) >> (8 * i)) & 0xFF));
  }
  void u8(uint8_t value) { integer(value); }
  void u16(uint16_t value) { integer(value); }
  void u32(uint32_t value) { integer(value); }
  void u64(uint64_t value) { integer(value); }
  void string(std::string_view text) {
    u32(static_cast<uint32_t>(text.size()));
    raw(text);
  }
  void raw(std::string_view data) { out_.append(data); }
  void string_map(const std::map<std::string, std::string>& map) {
    std::string entries;
    Writer inner(entries);
    for (const auto& [key, value] : map) {
      inner.string(key);
      inner.string(value);
    }
    string(entries);  // a uint32 byte length, then the entries
  }
  void u16_u64_map(const std::map<uint16_t, uint64_t>& map) {
    u32(static_cast<uint32_t>(map.size() * (sizeof(uint16_t) + sizeof(uint64_t))));
    for (const auto& [key, value] : map) {
      u16(key);
      u64(value);
    }
  }

 private:
  std::string& out_;
};

// Appends <opcode><uint64 content length><content> to `out`.
void append_record(std::string& out, Opcode opcode, std::string_view content);

// Thrown by Reader when a field runs past the end of its record.
class Truncated : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Reader {
 public:
  explicit Reader(std::string_view data) : data_(data) {}

  template <class Int>
  Int integer(const char* field) {
    need(sizeof(Int), field);
    uint64_t value = 0;
    for (size_t i = 0; i < sizeof(Int); ++i)
      value |= static_cast<uint64_t>(static_cast<uint8_t>(data_[pos_ + i])) << (8 * i);
    pos_ += sizeof(Int);
    return static_cast<Int>(value);
  }
  uint8_t u8(const char* field) { return integer<uint8_t>(field); }
  uint16_t u16(const char* field) { return integer<uint16_t>(field); }
  uint32_t u32(const char* field) { return integer<uint32_t>(field); }
  uint64_t u64(const char* field) { return integer<uint64_t>(field); }
  std::string_view raw(uint64_t size, const char* field) {
    need(size, field);
    const auto view = data_.substr(pos_, size);
    pos_ += size;
    return view;
  }
  std::string string(const char* field) { return std::string(raw(u32(field), field)); }
  std::map<std::string, std::string> string_map(const char* field) {
    Reader entries(raw(u32(field), field));
    std::map<std::string, std::string> map;
    while (!entries.at_end()) {
      auto key = entries.string(field);
      map[key] = entries.string(field);
    }
    return map;
  }
  std::map<uint16_t, uint64_t> u16_u64_map(const char* field) {
    Reader entries(raw(u32(field), field));
    std::map<uint16_t, uint64_t> map;
    while (!entries.at_end()) {
      const auto key = entries.u16(field);
      map[key] = entries.u64(field);
    }
    return map;
  }
  std::string_view rest() {
    const auto view = data_.substr(pos_);
    pos_ = data_.size();
    return view;
  }
  bool at_end() const { return pos_ >= data_.size(); }
  size_t position() const { return pos_; }

 private:
  void need(uint64_t size, const char* field) const {
    if (size > data_.size() - pos_) {
      throw Truncated(std::string("field '") + field + "' needs " + std::to_string(size) + " bytes, " +
                      std::to_string(data_.size() - pos_) + " are left in the record");
    }
  }

  std::string_view data_;
  size_t pos_ = 0;
};

}  // namespace fourlegs::record::bytes
