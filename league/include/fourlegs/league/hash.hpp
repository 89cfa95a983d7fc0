#pragma once
// FNV-1a (64 bit): a fixed, portable hash of a name or a text, for seeds derived from names (the
// fault layer's per-link randomness) and fingerprints of texts (a sweep variant's config). Not
// for security.

#include <cstdint>
#include <string_view>

namespace fourlegs::league {

constexpr std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  return hash;
}

}  // namespace fourlegs::league
