// The 2005 RoboCupGameControlData (version 4, "RGme"): byte layout, validation and the loopback
// broadcast.

#include <fourlegs/game_controller/gc_packet.hpp>

#include <gtest/gtest.h>

#include <vector>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace fourlegs::game_controller {
namespace {

// Every field a different value, so a field out of place shows.
GameControlData sample() {
  GameControlData data;
  data.state = 3;
  data.first_half = 0;
  data.kick_off_team = 1;
  data.secs_remaining = 417;
  data.drop_in_team = 1;
  data.drop_in_time = 12;
  for (uint32_t team = 0; team < 2; ++team) {
    data.teams[team].team_number = 11 + team;
    data.teams[team].team_colour = team;
    data.teams[team].score = 2 + 3 * team;
    for (uint32_t i = 0; i < 4; ++i) {
      data.teams[team].players[i].penalty = (team * 4 + i) % 10;
      data.teams[team].players[i].secs_till_unpenalised = 100 * team + 10 * i + 1;
    }
  }
  return data;
}

void put_u32_le(std::vector<uint8_t>& out, uint32_t value) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(value >> (8 * i)));
}

TEST(GcPacket, SizeIsHeaderPlusSevenWordsPlusTwoTeams) {
  // header[4] + version, state, firstHalf, kickOffTeam, secsRemaining, dropInTeam, dropInTime
  // + 2 * (teamNumber, teamColour, score + 4 * (penalty, secsTillUnpenalised))
  EXPECT_EQ(kGcPacketBytes, 4u + 7u * 4u + 2u * (3u + 4u * 2u) * 4u);
  EXPECT_EQ(kGcPacketBytes, 120u);
  EXPECT_EQ(encode(sample()).size(), 120u);
  EXPECT_EQ(kGcPort, 3838);
}

TEST(GcPacket, RoundTrip) {
  const auto data = sample();
  const auto bytes = encode(data);
  const auto decoded = decode(bytes);
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(*decoded, data);
  EXPECT_EQ(*decode(encode(GameControlData{})), GameControlData{});
}

TEST(GcPacket, ExactByteLayoutIsLittleEndianInStructOrder) {
  const auto data = sample();
  std::vector<uint8_t> expected = {'R', 'G', 'm', 'e'};
  for (const uint32_t word : {4u, data.state, data.first_half, data.kick_off_team, data.secs_remaining,
                              data.drop_in_team, data.drop_in_time}) {
    put_u32_le(expected, word);
  }
  for (const auto& team : data.teams) {
    put_u32_le(expected, team.team_number);
    put_u32_le(expected, team.team_colour);
    put_u32_le(expected, team.score);
    for (const auto& player : team.players) {
      put_u32_le(expected, player.penalty);
      put_u32_le(expected, player.secs_till_unpenalised);
    }
  }
  const auto bytes = encode(data);
  EXPECT_EQ(std::vector<uint8_t>(bytes.begin(), bytes.end()), expected);

  // Spot checks at fixed offsets, independent of the loop above.
  EXPECT_EQ(bytes[4], 4);  // version, low byte first
  EXPECT_EQ(bytes[5], 0);
  EXPECT_EQ(bytes[8], 3);                        // state
  EXPECT_EQ(bytes[20], 417 & 0xFF);              // secsRemaining
  EXPECT_EQ(bytes[21], 417 >> 8);                //
  EXPECT_EQ(bytes[32], 11);                      // teams[0].teamNumber
  EXPECT_EQ(bytes[40], 2);                       // teams[0].score
  EXPECT_EQ(bytes[44 + 4], 1);                   // teams[0].players[0].secsTillUnpenalised
  EXPECT_EQ(bytes[76], 12);                      // teams[1].teamNumber
  EXPECT_EQ(bytes[116], (100 + 30 + 1) & 0xFF);  // teams[1].players[3].secsTillUnpenalised
}

TEST(GcPacket, ALargeValueIsLittleEndian) {
  GameControlData data;
  data.secs_remaining = 0x01020304u;
  const auto bytes = encode(data);
  EXPECT_EQ(bytes[20], 0x04);
  EXPECT_EQ(bytes[21], 0x03);
  EXPECT_EQ(bytes[22], 0x02);
  EXPECT_EQ(bytes[23], 0x01);
  EXPECT_EQ(decode(bytes)->secs_remaining, 0x01020304u);
}

TEST(GcPacket, DecodeRejectsAWrongHeader) {
  for (size_t i = 0; i < 4; ++i) {
    auto bytes = encode(sample());
    bytes[i] ^= 0x20;  // "rGme", "Rgme", ...
    EXPECT_FALSE(decode(bytes).has_value()) << "header byte " << i;
  }
}

TEST(GcPacket, DecodeRejectsAnotherVersion) {
  for (const uint32_t version : {0u, 3u, 5u, 7u, 0x04000000u /* 4 big-endian */}) {
    auto bytes = encode(sample());
    for (int i = 0; i < 4; ++i) bytes[4 + static_cast<size_t>(i)] = static_cast<uint8_t>(version >> (8 * i));
    EXPECT_FALSE(decode(bytes).has_value()) << "version " << version;
  }
}

TEST(GcPacket, DecodeRejectsAWrongSize) {
  const auto bytes = encode(sample());
  EXPECT_FALSE(decode(std::span<const uint8_t>()).has_value());
  EXPECT_FALSE(decode(std::span<const uint8_t>(bytes.data(), 4)).has_value());
  EXPECT_FALSE(decode(std::span<const uint8_t>(bytes.data(), bytes.size() - 1)).has_value());
  std::vector<uint8_t> longer(bytes.begin(), bytes.end());
  longer.push_back(0);
  EXPECT_FALSE(decode(longer).has_value());
}

class Receiver {
 public:
  Receiver() : fd_(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0)) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = 0;  // ephemeral
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bound_ = fd_ >= 0 && ::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0;
    socklen_t length = sizeof(address);
    if (bound_ && ::getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length) == 0) {
      port_ = ntohs(address.sin_port);
    }
  }
  Receiver(const Receiver&) = delete;
  Receiver& operator=(const Receiver&) = delete;
  ~Receiver() {
    if (fd_ >= 0) ::close(fd_);
  }

  bool bound() const { return bound_ && port_ != 0; }
  uint16_t port() const { return port_; }

  // One datagram, or empty after timeout_ms; from is where it came from.
  std::vector<uint8_t> receive(int timeout_ms, sockaddr_in& from) {
    pollfd poll_fd{fd_, POLLIN, 0};
    if (::poll(&poll_fd, 1, timeout_ms) != 1) return {};
    std::vector<uint8_t> buffer(2048);
    socklen_t length = sizeof(from);
    const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), 0, reinterpret_cast<sockaddr*>(&from), &length);
    if (n < 0) return {};
    buffer.resize(static_cast<size_t>(n));
    return buffer;
  }

 private:
  int fd_;
  bool bound_ = false;
  uint16_t port_ = 0;
};

TEST(GcBroadcaster, SendsADecodablePacketOverLoopback) {
  Receiver receiver;
  ASSERT_TRUE(receiver.bound());
  GcBroadcaster broadcaster(receiver.port());
  EXPECT_EQ(broadcaster.port(), receiver.port());
  const auto data = sample();
  ASSERT_TRUE(broadcaster.send(data));
  sockaddr_in from{};
  const auto datagram = receiver.receive(2000, from);
  ASSERT_EQ(datagram.size(), kGcPacketBytes);
  EXPECT_EQ(ntohl(from.sin_addr.s_addr), INADDR_LOOPBACK);
  const auto decoded = decode(datagram);
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(*decoded, data);
  EXPECT_EQ(broadcaster.packets_sent(), 1u);
  EXPECT_EQ(broadcaster.send_failures(), 0u);
}

TEST(GcBroadcaster, KeepsSendingAfterAMove) {
  Receiver receiver;
  ASSERT_TRUE(receiver.bound());
  GcBroadcaster first(receiver.port());
  GcBroadcaster second = std::move(first);
  auto data = sample();
  data.teams[1].score = 9;
  ASSERT_TRUE(second.send(data));
  sockaddr_in from{};
  const auto decoded = decode(receiver.receive(2000, from));
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(decoded->teams[1].score, 9u);
  EXPECT_FALSE(first.send(data));  // a moved-from broadcaster has no socket, and counts that
  EXPECT_EQ(first.send_failures(), 1u);
}

TEST(GcBroadcaster, SendingWithNobodyListeningIsNotAFailure) {
  uint16_t port = 0;
  {
    Receiver receiver;  // find a free port, then close it again
    ASSERT_TRUE(receiver.bound());
    port = receiver.port();
  }
  GcBroadcaster broadcaster(port);
  EXPECT_TRUE(broadcaster.send(sample()));
  EXPECT_TRUE(broadcaster.send(sample()));
  EXPECT_EQ(broadcaster.send_failures(), 0u);
}

}  // namespace
}  // namespace fourlegs::game_controller
