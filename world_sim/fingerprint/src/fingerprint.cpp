#include "fourlegs/fingerprint/fingerprint.hpp"

#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>

namespace fourlegs::fingerprint {
namespace {

constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;
constexpr int kHexDigits = 16;
// frame, chain, ball, holder, referee, game, delivery and the robot slots.
constexpr std::size_t kFieldsPerLine = 7 + kSlots;

std::vector<std::string_view> split_on_spaces(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t at = 0;
  while (at < line.size()) {
    while (at < line.size() && line[at] == ' ') ++at;
    const std::size_t end = line.find(' ', at);
    const std::size_t stop = end == std::string_view::npos ? line.size() : end;
    if (stop > at) fields.push_back(line.substr(at, stop - at));
    at = stop;
  }
  return fields;
}

std::optional<std::uint32_t> parse_frame(std::string_view text) {
  if (text.empty() || text.size() > 10) return std::nullopt;
  std::uint64_t value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + static_cast<std::uint64_t>(c - '0');
  }
  if (value > std::numeric_limits<std::uint32_t>::max()) return std::nullopt;
  return static_cast<std::uint32_t>(value);
}

}  // namespace

Hasher& Hasher::add(std::uint64_t value) {
  for (int byte = 0; byte < 8; ++byte) {
    state_ ^= (value >> (8 * byte)) & 0xffU;
    state_ *= kFnvPrime;
  }
  return *this;
}

Hasher& Hasher::add(double value) {
  if (value == 0.0) value = 0.0;  // -0 hashes as +0
  if (std::isnan(value)) value = std::numeric_limits<double>::quiet_NaN();
  return add(std::bit_cast<std::uint64_t>(value));
}

FrameDigest Fingerprint::add(FrameDigest digest) {
  Hasher hasher;
  hasher.add(chain_)
      .add(static_cast<std::uint64_t>(digest.frame))
      .add(digest.ball)
      .add(digest.holder)
      .add(digest.referee)
      .add(digest.game)
      .add(digest.delivery);
  for (const std::uint64_t robot : digest.robots) hasher.add(robot);
  chain_ = hasher.value();
  digest.chain = chain_;
  last_frame_ = digest.frame;
  if (digest.frame > 0 && digest.frame % kCheckpointFrames == 0) checkpoints_.push_back({digest.frame, chain_});
  return digest;
}

std::string hash_text(std::uint64_t hash) {
  char text[kHexDigits + 1];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::optional<std::uint64_t> parse_hash(std::string_view text) {
  if (text.size() != kHexDigits) return std::nullopt;
  std::uint64_t value = 0;
  for (const char c : text) {
    int digit = 0;
    if (c >= '0' && c <= '9') {
      digit = c - '0';
    } else if (c >= 'a' && c <= 'f') {
      digit = c - 'a' + 10;
    } else {
      return std::nullopt;
    }
    value = (value << 4U) | static_cast<std::uint64_t>(digit);
  }
  return value;
}

std::string trace_header() {
  std::string header = "# fourlegs world fingerprint 2: frame chain ball holder referee game delivery";
  for (int slot = 0; slot < kSlots; ++slot) header += " slot" + std::to_string(slot);
  return header;
}

std::string trace_line(const FrameDigest& digest) {
  std::string line = std::to_string(digest.frame);
  for (const std::uint64_t part :
       {digest.chain, digest.ball, digest.holder, digest.referee, digest.game, digest.delivery}) {
    line += ' ';
    line += hash_text(part);
  }
  for (const std::uint64_t robot : digest.robots) {
    line += ' ';
    line += hash_text(robot);
  }
  return line;
}

ParsedLine parse_trace_line(std::string_view line) {
  if (line.empty() || line.front() == '#') return {};
  const std::vector<std::string_view> fields = split_on_spaces(line);
  if (fields.size() != kFieldsPerLine) {
    return {std::nullopt, "expected " + std::to_string(kFieldsPerLine) + " fields (frame and " +
                              std::to_string(kFieldsPerLine - 1) + " hashes), found " + std::to_string(fields.size())};
  }
  FrameDigest digest;
  const std::optional<std::uint32_t> frame = parse_frame(fields[0]);
  if (!frame) return {std::nullopt, "the frame '" + std::string(fields[0]) + "' is not a frame number"};
  digest.frame = *frame;
  std::array<std::uint64_t*, kFieldsPerLine - 1> parts{&digest.chain,   &digest.ball, &digest.holder,
                                                       &digest.referee, &digest.game, &digest.delivery};
  for (std::size_t slot = 0; slot < digest.robots.size(); ++slot) parts[6 + slot] = &digest.robots[slot];
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::optional<std::uint64_t> hash = parse_hash(fields[i + 1]);
    if (!hash)
      return {std::nullopt,
              "field " + std::to_string(i + 2) + " '" + std::string(fields[i + 1]) + "' is not 16 hex digits"};
    *parts[i] = *hash;
  }
  return {digest, ""};
}

}  // namespace fourlegs::fingerprint
