// Fast DDS's shared-memory files and their clean-up (shared_memory.hpp): made-up files in a
// folder of the test's own for the rules, and a real participant in a child process killed with
// SIGKILL for what a crash leaves in /dev/shm.

#include "dds_fixture.hpp"

#include <fourlegs/comms/shared_memory.hpp>

#include "../support/temp_dir.hpp"

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <thread>

namespace fourlegs::comms {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::eventually;
using testing::sensor_frame;
using testing::test_domain;

void touch(const fs::path& file, std::chrono::seconds age = 10s) {
  std::ofstream(file) << "x";
  fs::last_write_time(file, fs::file_time_type::clock::now() - age);
}

// A lock held as a living owner holds it (an flock of its own open file).
class HeldLock {
 public:
  HeldLock(const fs::path& file, int how) : fd_(::open(file.c_str(), O_RDONLY | O_CLOEXEC)) {
    if (fd_ >= 0 && ::flock(fd_, how | LOCK_NB) != 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~HeldLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool held() const { return fd_ >= 0; }

 private:
  int fd_;
};

TEST(SharedMemoryCleanup, RemovesOnlyWhatNoLivingProcessHolds) {
  fourlegs::testing::TempDir temp;
  const fs::path dir = temp.path();
  // A zombie segment, a living one, and a young one whose owner may not have locked it yet.
  touch(dir / "fastrtps_0123456789abcdef");
  touch(dir / "fastrtps_0123456789abcdef_el");
  touch(dir / "fastrtps_fedcba9876543210");
  touch(dir / "fastrtps_fedcba9876543210_el");
  touch(dir / "fastrtps_00000000000000aa", 0s);
  touch(dir / "fastrtps_00000000000000aa_el", 0s);
  // A zombie port with its mutex, and a port one reader still holds shared.
  touch(dir / "fastrtps_port7411");
  touch(dir / "fastrtps_port7411_el");
  touch(dir / "sem.fastrtps_port7411_mutex");
  touch(dir / "fastrtps_port7413");
  touch(dir / "fastrtps_port7413_el");
  touch(dir / "fastrtps_port7413_sl");
  touch(dir / "sem.fastrtps_port7413_mutex");
  // A port whose listener has gone (no lock file at all), and a young one.
  touch(dir / "fastrtps_port7415");
  touch(dir / "sem.fastrtps_port7415_mutex");
  touch(dir / "fastrtps_port7417", 0s);
  // Not Fast DDS's, or not a lock file: never touched.
  for (const char* other : {"fastrtps_short_el", "fastrtps_port74x1_el", "other_el", "sem.other", "fastrtps_ABCDEF"})
    touch(dir / other);

  const HeldLock segment_owner(dir / "fastrtps_fedcba9876543210_el", LOCK_EX);
  const HeldLock port_reader(dir / "fastrtps_port7413_sl", LOCK_SH);
  ASSERT_TRUE(segment_owner.held() && port_reader.held());

  const auto counts = clean_shared_memory(dir, 1s);
  EXPECT_EQ(counts.segments, 1);
  EXPECT_EQ(counts.ports, 2);
  EXPECT_EQ(counts.in_use, 3);
  EXPECT_EQ(counts.failed_removals, 0);
  for (const char* gone :
       {"fastrtps_0123456789abcdef", "fastrtps_0123456789abcdef_el", "fastrtps_port7411", "fastrtps_port7411_el",
        "sem.fastrtps_port7411_mutex", "fastrtps_port7415", "sem.fastrtps_port7415_mutex"})
    EXPECT_FALSE(fs::exists(dir / gone)) << gone;
  for (const char* kept : {"fastrtps_fedcba9876543210", "fastrtps_fedcba9876543210_el", "fastrtps_00000000000000aa",
                           "fastrtps_00000000000000aa_el", "fastrtps_port7413", "fastrtps_port7413_el",
                           "fastrtps_port7413_sl", "sem.fastrtps_port7413_mutex", "fastrtps_port7417",
                           "fastrtps_short_el", "fastrtps_port74x1_el", "other_el", "sem.other", "fastrtps_ABCDEF"})
    EXPECT_TRUE(fs::exists(dir / kept)) << kept;
  EXPECT_EQ(clean_shared_memory(dir / "absent", 1s).in_use, 0) << "no folder: nothing to clean";
}

// The test's own instrument: a UDP transport that counts the bytes it receives. (What it is
// offered to send says nothing: Fast DDS offers every message to every sender resource, and the
// UDP one skips destinations that are not UDP.)
namespace ft = eprosima::fastdds::rtps;

class CountingDescriptor : public ft::ChainingTransportDescriptor {
 public:
  CountingDescriptor(std::shared_ptr<ft::TransportDescriptorInterface> low,
                     std::shared_ptr<std::atomic<uint64_t>> counter)
      : ChainingTransportDescriptor(std::move(low)), received(std::move(counter)) {}
  ft::TransportInterface* create_transport() const override;
  std::shared_ptr<std::atomic<uint64_t>> received;
};

class CountingTransport : public ft::ChainingTransport {
 public:
  explicit CountingTransport(const CountingDescriptor& descriptor)
      : ChainingTransport(descriptor), descriptor_(descriptor) {}
  ~CountingTransport() override { low_level_transport_.reset(); }
  ft::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }
  bool send(eprosima::fastrtps::rtps::SenderResource* low, const eprosima::fastrtps::rtps::octet* buffer, uint32_t size,
            eprosima::fastrtps::rtps::LocatorsIterator* begin, eprosima::fastrtps::rtps::LocatorsIterator* end,
            const std::chrono::steady_clock::time_point& timeout) override {
    return low->send(buffer, size, begin, end, timeout);
  }
  void receive(ft::TransportReceiverInterface* next, const eprosima::fastrtps::rtps::octet* buffer, uint32_t size,
               const eprosima::fastrtps::rtps::Locator_t& local,
               const eprosima::fastrtps::rtps::Locator_t& remote) override {
    descriptor_.received->fetch_add(size);
    next->OnDataReceived(buffer, size, local, remote);
  }

 private:
  CountingDescriptor descriptor_;
};

ft::TransportInterface* CountingDescriptor::create_transport() const { return new CountingTransport(*this); }

ParticipantOptions counted(const std::string& name, bool shared_memory,
                           std::shared_ptr<std::atomic<uint64_t>> received) {
  return {.domain_id = test_domain(),
          .name = name,
          .transport_decorator =
              [received](std::shared_ptr<ft::TransportDescriptorInterface> udp) {
                return std::make_shared<CountingDescriptor>(std::move(udp), received);
              },
          .shared_memory = shared_memory};
}

// Twenty camera frames (66 kB each) from the simulator to a robot: with shared memory none of
// them crosses UDP (what UDP still carries is discovery and liveliness, a few kB); without, all
// of them do. Either way every frame arrives whole.
// Both participants are in this process: route them through the transports (participant.hpp).
class SharedMemoryTransport : public ::testing::TestWithParam<bool> {
 protected:
  static void SetUpTestSuite() { route_intraprocess_through_transport(); }
};

TEST_P(SharedMemoryTransport, CarriesTheCameraFramesInsteadOfUdp) {
  const bool shared_memory = GetParam();
  auto sim_udp = std::make_shared<std::atomic<uint64_t>>(0);
  auto robot_udp = std::make_shared<std::atomic<uint64_t>>(0);
  Participant sim(counted("world_sim", shared_memory, sim_udp));
  Participant robot(counted("robot_agent/blue/1", shared_memory, robot_udp));
  EXPECT_EQ(sim.raw()->get_qos().transport().user_transports.size(), shared_memory ? 2u : 1u);
  Writer<SensorFrame> out(sim, {.team = 0, .player = 1});
  Reader<SensorFrame> in(robot, {.team = 0, .player = 1});
  ASSERT_TRUE(eventually([&] { return out.matched_readers() == 1 && in.matched_writers() == 1; }));
  constexpr int kFrames = 20;
  const uint64_t received_before = robot_udp->load();
  int received = 0;
  for (int frame = 0; frame < kFrames; ++frame) {
    ASSERT_TRUE(out.write(sensor_frame(0, 1)));
    const auto got = in.wait(3000ms);
    ASSERT_TRUE(got) << "frame " << frame;
    EXPECT_EQ(got->image_yuv422().size(), CAMERA_IMAGE_BYTES);
    ++received;
  }
  const uint64_t udp_bytes = robot_udp->load() - received_before;
  RecordProperty("udp_bytes_for_20_frames", static_cast<int>(udp_bytes));
  EXPECT_EQ(received, kFrames);
  if (shared_memory) {
    EXPECT_LT(udp_bytes, 20000u) << "camera frames went by UDP";
  } else {
    EXPECT_GE(udp_bytes, static_cast<uint64_t>(kFrames) * CAMERA_IMAGE_BYTES);
  }
}

INSTANTIATE_TEST_SUITE_P(Transports, SharedMemoryTransport, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& param_info) {
                           return param_info.param ? std::string("SharedMemory") : std::string("UdpOnly");
                         });

// The fault layer sits in UDP and must see every sample: with it on, shared memory is not used.
TEST(SharedMemoryTransport, IsNeverUsedWithTheFaultLayer) {
  const ParticipantOptions options{
      .domain_id = test_domain(), .name = "robot_agent/blue/2", .fault_injection = true, .shared_memory = true};
  EXPECT_FALSE(uses_shared_memory(options));
  EXPECT_TRUE(uses_shared_memory({.shared_memory = true}));
  EXPECT_FALSE(uses_shared_memory({}));
  Participant robot(options);
  const auto transports = robot.raw()->get_qos().transport().user_transports;
  ASSERT_EQ(transports.size(), 1u);
  EXPECT_TRUE(is_fault_transport(*transports.front()));
}

std::set<std::string> fast_dds_files() {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator("/dev/shm")) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("fastrtps_") || name.starts_with("sem.fastrtps_")) names.insert(name);
  }
  return names;
}

// The child: a participant with shared memory that has sent a camera frame by it, waiting to be
// killed. It is this test binary again, run with kChildVariable naming the file to write when it
// is up (so no thread of the parent's is copied, as a bare fork would); the check runs before
// main, so the child never enters GoogleTest.
constexpr const char* kChildVariable = "FOURLEGS_SHM_TEST_CHILD";

[[noreturn]] void hold_a_participant_until_killed(const char* ready) {
  Participant sim({.domain_id = test_domain(), .name = "world_sim", .shared_memory = true});
  Participant robot({.domain_id = test_domain(), .name = "robot_agent/blue/1", .shared_memory = true});
  Writer<SensorFrame> out(sim, {.team = 0, .player = 1});
  Reader<SensorFrame> in(robot, {.team = 0, .player = 1});
  const bool delivered = eventually([&] { return out.matched_readers() == 1; }) && out.write(sensor_frame(0, 1)) &&
                         in.wait(3000ms).has_value();
  if (delivered) std::ofstream(ready) << "ready";
  std::this_thread::sleep_for(60s);
  std::_Exit(delivered ? 0 : 1);
}

const bool kIsChild = [] {
  if (const char* ready = std::getenv(kChildVariable)) hold_a_participant_until_killed(ready);
  return false;
}();

TEST(SharedMemoryCleanup, RemovesWhatAKilledProcessLeft) {
  fourlegs::testing::TempDir temp;
  const fs::path ready = temp.path() / "ready";
  const auto before = fast_dds_files();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::setenv(kChildVariable, ready.c_str(), 1);
    ::execl("/proc/self/exe", "shared_memory_child", nullptr);
    ::_exit(127);
  }
  const bool started = eventually([&] { return fs::exists(ready); }, 20000ms);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(started) << "the child never had its participant up (or its frame never arrived by shared memory)";
  ASSERT_FALSE(kIsChild);
  std::set<std::string> left;
  for (const auto& name : fast_dds_files())
    if (!before.contains(name)) left.insert(name);
  ASSERT_FALSE(left.empty()) << "a killed participant leaves its shared-memory files (Fast DDS 2.9)";

  std::this_thread::sleep_for(300ms);  // older than clean_shared_memory's min_age
  const auto counts = clean_shared_memory();
  EXPECT_GE(counts.segments, 2) << "each of the child's two participants had a segment";
  EXPECT_GE(counts.ports, 2);
  for (const auto& name : left) EXPECT_FALSE(fs::exists(fs::path("/dev/shm") / name)) << name << " is still there";
}

}  // namespace
}  // namespace fourlegs::comms
