#pragma once
// match.hosts: netns (docs/faults.md "Separate hosts: network namespaces"): every robot in its
// own Linux network namespace, the field processes (game controller, simulator, the launcher's
// own participant) in one more, all joined by veth pairs to a bridge in a "switch" namespace.
// The controller's net commands become nftables rules on that bridge, so loss and partitions
// act in a real kernel network stack instead of beneath DDS. Needs root (CAP_NET_ADMIN and
// CAP_SYS_ADMIN) and the ip and nft commands; nothing is added to the caller's namespace.

#include <fourlegs/idl/net_faults.h>
#include <fourlegs/comms/fault_layer.hpp>
#include <fourlegs/runtime/config.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fourlegs::launcher {

// The message a user gets when netns mode cannot run here, or nullopt when it can.
std::optional<std::string> netns_unavailable();

// The namespace name prefix of the launcher with this pid: "fl<pid>-".
std::string netns_prefix(int launcher_pid);

// One namespace of a match and what runs in it.
struct NetnsHost {
  std::string role;               // "field", or a robot's process name ("robot_agent/blue/2")
  std::string netns;              // namespace name, e.g. fl4711-b2
  std::string address;            // its veth's IPv4 address
  comms::FaultEndpoint endpoint;  // which side of a LinkFault it is (the field is no robot)
  int fd = -1;                    // open /run/netns/<netns>, for setns()
  uint64_t inode = 0;             // its namespace inode, as /proc/<pid>/ns/net shows it
};

class NetnsHosts {
 public:
  // Removes the leftovers of launchers that died, then creates the switch, the field and one
  // namespace per robot of `config`. Throws std::runtime_error naming the step that failed,
  // after removing what it had created.
  explicit NetnsHosts(const runtime::MatchConfig& config);
  // Deletes every namespace it created (with them their veths, bridge and nft table).
  ~NetnsHosts();
  NetnsHosts(const NetnsHosts&) = delete;
  NetnsHosts& operator=(const NetnsHosts&) = delete;

  // Every namespace's address: the DDS unicast discovery peers of every process.
  std::vector<std::string> addresses() const;
  // The namespace a process of the match runs in: its own for a robot, the field's otherwise.
  const NetnsHost& host_of(const std::string& process_name) const;
  // Moves the calling thread into the field namespace: sockets created afterwards (the
  // launcher's DDS participant) and threads started from it live there. Throws on failure.
  void enter_field();

  // Rewrites the bridge's rules for a new net/faults plan; an older or equal revision is
  // ignored. Returns false (and says why on stderr) when nft refused the rules.
  bool apply(const NetFaults& faults);
  // Packets the rules have dropped so far, per named counter and in all (-1: nft failed).
  nlohmann::json counters() const;
  int64_t dropped_packets() const;
  // For results.json: namespaces, addresses, counters, what was not supported.
  nlohmann::json summary() const;

 private:
  void create(const runtime::MatchConfig& config);
  void destroy();
  std::string ruleset_for(const NetFaults& faults);

  std::string prefix_;
  std::string switch_netns_;
  int switch_fd_ = -1;
  int original_fd_ = -1;              // the namespace the launcher started in, to return to
  std::vector<std::string> created_;  // namespace names, in order of creation
  std::vector<NetnsHost> hosts_;      // field first, then the robots
  std::optional<uint32_t> revision_;
  int revisions_applied_ = 0;
  std::vector<std::string> unsupported_;
  std::vector<std::string> rules_;  // the rules in force, as nft text
};

}  // namespace fourlegs::launcher
