#pragma once
// The network faults in force (docs/scripts.md, "net"; docs/faults.md): what the script's and
// the console's `net` commands have set, as the NetFaults message the controller publishes on
// net/faults. Every participant of a match run with match.fault_injection follows it beneath
// DDS.

#include <fourlegs/idl/net_faults.h>
#include <fourlegs/game_controller/script.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fourlegs::game_controller {

class NetPlan {
 public:
  // `first_revision`: where the revisions start. The fault layer ignores a plan whose revision
  // is not newer than the one in force, so a restarted controller starts from the clock
  // (first_revision_from_clock) rather than from 1.
  explicit NetPlan(std::uint32_t first_revision, std::uint32_t seed);

  // Each command replaces an earlier fault of the same kind on the same link; a partition
  // cuts both directions between every member of one set and every member of the other;
  // heal clears everything. A command that would need more than kMaxLinks links (net/faults
  // carries at most 64) changes nothing and returns why.
  static constexpr std::size_t kMaxLinks = 64;
  std::optional<std::string> apply(const script::NetLoss& command);
  std::optional<std::string> apply(const script::NetDuplicate& command);
  std::optional<std::string> apply(const script::NetDelay& command);
  std::optional<std::string> apply(const script::NetPartition& command);
  std::optional<std::string> apply(const script::NetHeal& command);

  std::uint32_t revision() const { return revision_; }
  const std::vector<LinkFault>& links() const { return links_; }
  // The message to publish: revision, seed and one LinkFault per link and kind.
  NetFaults message() const;

 private:
  enum class Kind : std::uint8_t { Loss, Duplicate, Delay, Partition };
  struct Endpoint {
    std::uint8_t team;
    std::uint8_t player;
    friend bool operator==(const Endpoint&, const Endpoint&) = default;
  };
  void set(Kind kind, Endpoint from, Endpoint to, const LinkFault& fault);
  void set_selected(Kind kind, const script::LinkSelector& links, const LinkFault& fault);
  std::optional<std::string> check_room(std::size_t more_links) const;

  std::uint32_t revision_;
  std::uint32_t seed_;
  std::vector<LinkFault> links_;
  std::vector<Kind> kinds_;  // parallel to links_
};

// Seconds since 2025-01-01 (UTC): a revision base that grows across controller restarts.
std::uint32_t first_revision_from_clock();

}  // namespace fourlegs::game_controller
