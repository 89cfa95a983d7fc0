// A match's security folder (match_security.hpp) made with OpenSSL, and secure participants over
// real Fast DDS on loopback: who may write what is the permissions', and a participant without
// the match's credentials hears nothing.

#include <fourlegs/comms/endpoint.hpp>
#include <fourlegs/comms/identity.hpp>
#include <fourlegs/runtime/match_security.hpp>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

namespace fourlegs::runtime {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class TempFolder {
 public:
  TempFolder() : path_(fs::temp_directory_path() / ("match_security_test_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
  }
  ~TempFolder() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

unsigned mode_of(const fs::path& path) {
  struct stat info {};
  ::stat(path.c_str(), &info);
  return info.st_mode & 0777u;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

template <class Condition>
bool eventually(Condition condition, std::chrono::milliseconds timeout = 8000ms) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(10ms);
  }
  return condition();
}

const std::vector<std::string> kProcesses{"world_sim", "game_controller", "robot_agent/blue/1", "robot_agent/red/1"};

TEST(MatchSecurity, TheFolderHoldsACaAnIdentityPerProcessAndSignedDocuments) {
  TempFolder temp;
  const fs::path folder = temp.path() / "security";
  const auto identities = security_identities(kProcesses);
  ASSERT_FALSE(make_match_security(folder, identities, 17, std::nullopt));
  EXPECT_EQ(mode_of(folder), 0700u);
  EXPECT_EQ(mode_of(folder / "ca.key"), 0600u);
  for (const auto& identity : identities) {
    const auto files = comms::security_files_in(folder, identity);
    EXPECT_FALSE(comms::check_security_files(files)) << identity;
    EXPECT_EQ(mode_of(files.private_key), 0600u) << identity;
  }
  // The signed documents verify against the match's CA, and say what they should.
  const std::string verify = "openssl smime -verify -CAfile " + (folder / "ca.pem").string() + " -in " +
                             (folder / "permissions.p7s").string() + " -out /dev/null 2>/dev/null";
  EXPECT_EQ(std::system(verify.c_str()), 0);
  const std::string permissions = read(folder / "permissions.p7s");
  EXPECT_NE(permissions.find("<subject_name>CN=robot_agent_blue_1,O=fourlegs</subject_name>"), std::string::npos);
  EXPECT_NE(permissions.find("<partition>team_blue</partition>"), std::string::npos);
  const std::string governance = read(folder / "governance.p7s");
  EXPECT_NE(governance.find("<allow_unauthenticated_participants>false"), std::string::npos);
  EXPECT_NE(governance.find("<domains><id>17</id></domains>"), std::string::npos);
}

TEST(MatchSecurity, ARobotIsGrantedItsOwnTeamsMessagesOnly) {
  const std::string xml = permissions_xml({"robot_agent/red/3"}, 5);
  EXPECT_NE(xml.find("<partition>team_red</partition>"), std::string::npos);
  EXPECT_EQ(xml.find("team_blue"), std::string::npos);
  EXPECT_EQ(xml.find("<topic>gc/state</topic></topics>\n        </publish>"), std::string::npos);
  EXPECT_NE(xml.find("<partition>robot_red_3</partition>"), std::string::npos) << "its own camera only";
  const std::string controller = permissions_xml({"game_controller"}, 5);
  EXPECT_NE(controller.find("<publish>\n          <topics><topic>gc/state</topic>"), std::string::npos);
}

TEST(MatchSecurity, AUserCaSignsTheMatchAndAnotherHostsIdentity) {
  TempFolder temp;
  const fs::path own = temp.path() / "own_ca";
  fs::create_directories(own);
  const std::string make_ca =
      "openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:P-256 -nodes -subj /CN=lab -keyout " +
      (own / "ca.key").string() + " -out " + (own / "ca.pem").string() + " -days 30 2>/dev/null";
  ASSERT_EQ(std::system(make_ca.c_str()), 0);
  const UserCa ca{own / "ca.pem", own / "ca.key"};
  const fs::path folder = temp.path() / "security";
  ASSERT_FALSE(make_match_security(folder, security_identities(kProcesses), 9, ca));
  EXPECT_FALSE(fs::exists(folder / "ca.key")) << "the user's key stays where it is";
  EXPECT_EQ(read(folder / "ca.pem"), read(own / "ca.pem"));
  const fs::path other_host = temp.path() / "other_host";
  fs::create_directories(other_host);
  ASSERT_FALSE(issue_identity(other_host, "robot_agent/red/1", ca));
  const std::string verify = "openssl verify -CAfile " + (own / "ca.pem").string() + " " +
                             (other_host / "robot_agent_red_1.pem").string() + " > /dev/null 2>&1";
  EXPECT_EQ(std::system(verify.c_str()), 0);
}

TEST(MatchSecurity, ABrokenCaIsNamed) {
  TempFolder temp;
  fs::create_directories(temp.path());
  std::ofstream(temp.path() / "bad.pem") << "not a certificate\n";
  std::ofstream(temp.path() / "bad.key") << "not a key\n";
  const auto error = make_match_security(temp.path() / "security", security_identities(kProcesses), 9,
                                         UserCa{temp.path() / "bad.pem", temp.path() / "bad.key"});
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("world_sim"), std::string::npos) << *error;
}

// Secure participants over loopback: the permissions decide who writes what.
class SecureDds : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    comms::route_intraprocess_through_transport();
    folder_ = new TempFolder();
    domain_ = comms::pick_free_domain(static_cast<uint32_t>(::getpid()));
    ASSERT_FALSE(
        make_match_security(folder_->path() / "security", security_identities(kProcesses), domain_, std::nullopt));
  }
  static void TearDownTestSuite() {
    delete folder_;
    folder_ = nullptr;
  }
  static comms::ParticipantOptions secure(const std::string& name, const std::string& as = {}) {
    return {.domain_id = domain_,
            .name = name,
            .match_id = "secure-test",
            .security = comms::security_files_in(folder_->path() / "security", as.empty() ? name : as)};
  }
  static TempFolder* folder_;
  static int domain_;
};
TempFolder* SecureDds::folder_ = nullptr;
int SecureDds::domain_ = 0;

GameState a_state(uint32_t revision) {
  GameState state;
  state.revision(revision);
  state.state(STATE_PLAYING);
  state.drop_in_team(255);
  for (uint8_t colour = 0; colour < 2; ++colour) state.teams()[colour].team_colour(colour);
  return state;
}

TEST_F(SecureDds, TheControllerIsHeardAndAParticipantWithoutCredentialsHearsNothing) {
  comms::Participant robot(secure("robot_agent/blue/1"));
  comms::Reader<GameState> states(robot, {.clock = comms::ClockMode::Realtime});
  comms::Participant controller(secure("game_controller"));
  comms::Writer<GameState> out(controller, {.clock = comms::ClockMode::Realtime});
  // Two participants without credentials, on the match's domain, announcing its id.
  comms::Participant listener({.domain_id = domain_, .name = "robot_agent/blue/1", .match_id = "secure-test"});
  comms::Reader<GameState> eavesdropper(listener, {.clock = comms::ClockMode::Realtime});
  comms::Participant stranger({.domain_id = domain_, .name = "game_controller", .match_id = "secure-test"});
  comms::Writer<GameState> forger(stranger, {.clock = comms::ClockMode::Realtime});
  ASSERT_TRUE(eventually([&] { return states.matched_writers() == 1 && out.matched_readers() == 1; }));
  ASSERT_TRUE(eventually([&] { return eavesdropper.matched_writers() == 1; })) << "the strangers hear each other";
  ASSERT_TRUE(out.write(a_state(3)));
  const auto heard = states.wait(5000ms);
  ASSERT_TRUE(heard);
  EXPECT_EQ(heard->revision(), 3u);
  ASSERT_TRUE(forger.write(a_state(99)));
  const auto overheard = eavesdropper.wait(5000ms);
  ASSERT_TRUE(overheard);
  EXPECT_EQ(overheard->revision(), 99u) << "only the other stranger's state";
  EXPECT_FALSE(states.wait(300ms)) << "a sample of a participant without credentials arrived";
  EXPECT_FALSE(eavesdropper.wait(100ms)) << "the controller's state reached a participant without credentials";
  EXPECT_EQ(states.matched_writers(), 1u);
  EXPECT_EQ(out.matched_readers(), 1u);
}

TEST_F(SecureDds, ARedRobotsCredentialsCannotPublishBluesMessagesOrTheGameState) {
  comms::Participant blue(secure("robot_agent/blue/1"));
  comms::Reader<TeamMessage> inbox(blue, {.team = 0});
  comms::Reader<GameState> states(blue, {.clock = comms::ClockMode::Realtime});
  comms::Participant red(secure("robot_agent/red/1"));
  // The permissions refuse the writers themselves: Fast DDS does not create them.
  EXPECT_THROW(comms::Writer<TeamMessage>(red, {.team = 0}), std::runtime_error);
  EXPECT_THROW(comms::Writer<GameState>(red, {.clock = comms::ClockMode::Realtime}), std::runtime_error);
  comms::Writer<TeamMessage> own_team(red, {.team = 1});  // its own team's partition is allowed
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(inbox.matched_writers(), 0u);
  EXPECT_EQ(states.matched_writers(), 0u);
}

// A participant's name is not authenticated, its GUID is (DDS Security 9.3.3): red 1's
// credentials under blue 1's name cannot send blue 1's commands, though no blue 1 is there.
TEST_F(SecureDds, ANameIsTakenOnlyWithItsCertificate) {
  comms::Participant sim(secure("world_sim"));
  comms::Reader<ActuatorCommand> commands(sim);
  comms::Participant impostor(secure("robot_agent/blue/1", "robot_agent/red/1"));
  comms::Writer<ActuatorCommand> forged(impostor);
  comms::Participant red(secure("robot_agent/red/1"));
  comms::Writer<ActuatorCommand> own(red);
  ASSERT_TRUE(eventually([&] { return commands.matched_writers() == 2 && forged.matched_readers() == 1; }));
  ASSERT_TRUE(eventually([&] { return own.matched_readers() == 1; }));
  ActuatorCommand command;
  command.team(0);
  command.player(1);
  command.walk().cmd_type("sss");
  ASSERT_TRUE(forged.write(command));
  ASSERT_TRUE(eventually([&] { return commands.counters().rejected_by.counts().contains("sender"); }));
  command.team(1);
  ASSERT_TRUE(own.write(command));
  const auto heard = commands.wait(5000ms);
  ASSERT_TRUE(heard) << "red 1 under its own name and certificate is heard";
  EXPECT_EQ(heard->team(), 1);
  EXPECT_FALSE(commands.wait(200ms));
}

TEST(CertifiedPrefix, IsTheSubjectsHashBehindALeadingBit) {
  TempFolder temp;
  const fs::path folder = temp.path() / "security";
  ASSERT_FALSE(make_match_security(folder, {"world_sim", "game_controller"}, 3, std::nullopt));
  const auto sim = comms::certified_prefix(folder / "world_sim.pem");
  const auto controller = comms::certified_prefix(folder / "game_controller.pem");
  ASSERT_TRUE(sim && controller);
  EXPECT_NE(*sim, *controller);
  EXPECT_EQ((*sim)[0] & 0x80, 0x80);
  EXPECT_FALSE(comms::certified_prefix(folder / "governance.xml")) << "not a certificate";
  EXPECT_FALSE(comms::certified_prefix(folder / "missing.pem"));
}

// A participant begins the handshake only with higher GUIDs, and Cyclone DDS 0.10 can only
// begin (comms/security.hpp): the reader's certified prefix must be below every other one of a
// full 4 v 4 match, and its certificate must carry the subject its grant names.
TEST(CertifiedPrefix, TheToolReadersIsTheLowestSoItBeginsEveryHandshake) {
  TempFolder temp;
  const fs::path folder = temp.path() / "security";
  std::vector<std::string> processes{"world_sim", "game_controller"};
  for (unsigned team = 0; team < 2; ++team) {
    for (unsigned player = 1; player <= 4; ++player) processes.push_back(comms::robot_agent_name(team, player));
  }
  const auto identities = security_identities(processes);
  ASSERT_FALSE(make_match_security(folder, identities, 5, std::nullopt));
  const auto reader = comms::certified_prefix(comms::security_files_in(folder, kReaderIdentity).certificate);
  ASSERT_TRUE(reader);
  for (const auto& identity : identities) {
    if (identity == kReaderIdentity) continue;
    const auto other = comms::certified_prefix(comms::security_files_in(folder, identity).certificate);
    ASSERT_TRUE(other) << identity;
    EXPECT_LT(*reader, *other) << identity;
  }
  EXPECT_NE(read(folder / "permissions.xml").find("<subject_name>CN=tool_reader,OU=reader 36286,O=fourlegs<"),
            std::string::npos);
  const std::string subject = "openssl x509 -noout -subject -nameopt compat -in " +
                              comms::security_files_in(folder, kReaderIdentity).certificate.string() +
                              " | grep -qx 'subject=/O=fourlegs/OU=reader 36286/CN=tool_reader'";
  EXPECT_EQ(std::system(subject.c_str()), 0);
}

}  // namespace
}  // namespace fourlegs::runtime
