// The 2005 RoboCupGameControlData, version 4, "RGme": little-endian encoding and the loopback
// broadcaster. The layout is described in gc_packet.hpp.

#include <fourlegs/game_controller/gc_packet.hpp>

#include <cerrno>
#include <utility>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace fourlegs::game_controller {
namespace {

class Writer {
 public:
  explicit Writer(std::array<uint8_t, kGcPacketBytes>& out) : out_(out) {}
  void u32(uint32_t value) {
    for (int i = 0; i < 4; ++i) out_[pos_++] = static_cast<uint8_t>(value >> (8 * i));
  }
  void bytes(const std::array<char, 4>& chars) {
    for (const char c : chars) out_[pos_++] = static_cast<uint8_t>(c);
  }

 private:
  std::array<uint8_t, kGcPacketBytes>& out_;
  size_t pos_ = 0;
};

class Reader {
 public:
  explicit Reader(std::span<const uint8_t> in) : in_(in) {}
  uint32_t u32() {
    uint32_t value = 0;
    for (int i = 0; i < 4; ++i) value |= static_cast<uint32_t>(in_[pos_++]) << (8 * i);
    return value;
  }
  bool header_matches() {
    for (const char c : kGcHeader) {
      if (in_[pos_++] != static_cast<uint8_t>(c)) return false;
    }
    return true;
  }

 private:
  std::span<const uint8_t> in_;
  size_t pos_ = 0;
};

}  // namespace

std::array<uint8_t, kGcPacketBytes> encode(const GameControlData& data) {
  std::array<uint8_t, kGcPacketBytes> out{};
  Writer w(out);
  w.bytes(kGcHeader);
  w.u32(kGcVersion);
  w.u32(data.state);
  w.u32(data.first_half);
  w.u32(data.kick_off_team);
  w.u32(data.secs_remaining);
  w.u32(data.drop_in_team);
  w.u32(data.drop_in_time);
  for (const auto& team : data.teams) {
    w.u32(team.team_number);
    w.u32(team.team_colour);
    w.u32(team.score);
    for (const auto& player : team.players) {
      w.u32(player.penalty);
      w.u32(player.secs_till_unpenalised);
    }
  }
  return out;
}

std::optional<GameControlData> decode(std::span<const uint8_t> bytes) {
  if (bytes.size() != kGcPacketBytes) return std::nullopt;
  Reader r(bytes);
  if (!r.header_matches()) return std::nullopt;
  if (r.u32() != kGcVersion) return std::nullopt;
  GameControlData data;
  data.state = r.u32();
  data.first_half = r.u32();
  data.kick_off_team = r.u32();
  data.secs_remaining = r.u32();
  data.drop_in_team = r.u32();
  data.drop_in_time = r.u32();
  for (auto& team : data.teams) {
    team.team_number = r.u32();
    team.team_colour = r.u32();
    team.score = r.u32();
    for (auto& player : team.players) {
      player.penalty = r.u32();
      player.secs_till_unpenalised = r.u32();
    }
  }
  return data;
}

GcBroadcaster::GcBroadcaster(uint16_t port) : fd_(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0)), port_(port) {}

GcBroadcaster::GcBroadcaster(GcBroadcaster&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      port_(other.port_),
      packets_sent_(other.packets_sent_),
      send_failures_(other.send_failures_) {}

GcBroadcaster& GcBroadcaster::operator=(GcBroadcaster&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    port_ = other.port_;
    packets_sent_ = other.packets_sent_;
    send_failures_ = other.send_failures_;
  }
  return *this;
}

GcBroadcaster::~GcBroadcaster() {
  if (fd_ >= 0) ::close(fd_);
}

bool GcBroadcaster::send(const GameControlData& data) {
  if (fd_ < 0) {
    ++send_failures_;
    return false;
  }
  const auto packet = encode(data);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port_);
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // loopback only, by design
  ssize_t sent = -1;
  do {
    sent =
        ::sendto(fd_, packet.data(), packet.size(), MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&to), sizeof(to));
  } while (sent < 0 && errno == EINTR);
  if (sent != static_cast<ssize_t>(packet.size())) {
    ++send_failures_;
    return false;
  }
  ++packets_sent_;
  return true;
}

}  // namespace fourlegs::game_controller
