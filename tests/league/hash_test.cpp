#include <fourlegs/league/hash.hpp>

#include <gtest/gtest.h>

namespace fourlegs::league {
namespace {

TEST(Hash, Fnv1aGivesThePublishedValues) {
  // The FNV-1a 64-bit test vectors: the offset basis for no text, and "a", "foobar".
  EXPECT_EQ(fnv1a(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a("foobar"), 0x85944171f73967e8ULL);
  static_assert(fnv1a("a") == 0xaf63dc4c8601ec8cULL);  // usable at compile time
}

}  // namespace
}  // namespace fourlegs::league
