#include <fourlegs/comms/identity.hpp>
#include <fourlegs/comms/topics.hpp>
#include <fourlegs/runtime/match_security.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <fstream>
#include <sstream>

namespace fourlegs::runtime {

namespace fs = std::filesystem;

namespace {

constexpr std::array<comms::TopicKind, 8> kTopics{comms::TopicKind::GameState,   comms::TopicKind::GameEvent,
                                                  comms::TopicKind::TeamMessage, comms::TopicKind::Sensors,
                                                  comms::TopicKind::Command,     comms::TopicKind::World,
                                                  comms::TopicKind::SimControl,  comms::TopicKind::NetFaults};

std::string topic(comms::TopicKind kind) { return std::string(comms::topic_name(kind)); }

// Runs openssl with `args`; its output goes to `log`. The error, with the log's text, on a failure.
std::optional<std::string> openssl(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> argv{"openssl"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> raw;
  raw.reserve(argv.size() + 1);
  for (auto& arg : argv) raw.push_back(arg.data());
  raw.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return std::string("cannot start openssl: fork failed");
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
    }
    ::execvp("openssl", raw.data());
    _exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return std::nullopt;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  std::string what = "openssl " + args.front() + " failed";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) what += " (is OpenSSL installed? deploy/setup.sh installs it)";
  return what + ": " + text.str();
}

std::optional<std::string> write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  out.close();
  if (!out) return "cannot write " + path.string();
  return std::nullopt;
}

std::optional<std::string> make_key(const fs::path& key, const fs::path& log) {
  // P-256: a handshake per pair of participants, so the cheap curve keeps discovery fast.
  auto error =
      openssl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256", "-out", key.string()}, log);
  if (!error) ::chmod(key.c_str(), 0600);
  return error;
}

std::optional<std::string> sign(const fs::path& document, const fs::path& signed_document, const UserCa& ca,
                                const fs::path& log) {
  return openssl({"smime", "-sign", "-text", "-in", document.string(), "-out", signed_document.string(), "-signer",
                  ca.certificate.string(), "-inkey", ca.key.string()},
                 log);
}

struct Grant {
  std::vector<std::pair<std::string, std::vector<std::string>>> publish;    // topic, partitions ({} none)
  std::vector<std::pair<std::string, std::vector<std::string>>> subscribe;  // topic, partitions
};

Grant grant_of(const std::string& identity) {
  using comms::TopicKind;
  Grant grant;
  const std::vector<std::string> none;
  // Everyone may follow the fault plan (the fault layer reads net/faults in every process).
  grant.subscribe.emplace_back(topic(TopicKind::NetFaults), none);
  if (identity == comms::kWorldSimName) {
    grant.publish = {{topic(TopicKind::Sensors), {"robot_*"}}, {topic(TopicKind::World), none}};
    grant.subscribe.emplace_back(topic(TopicKind::Command), none);
    grant.subscribe.emplace_back(topic(TopicKind::SimControl), none);
    grant.subscribe.emplace_back(topic(TopicKind::GameState), none);
  } else if (identity == comms::kGameControllerName) {
    grant.publish = {
        {topic(TopicKind::GameState), none}, {topic(TopicKind::GameEvent), none}, {topic(TopicKind::SimControl), none}};
    grant.subscribe.emplace_back(topic(TopicKind::World), none);
    grant.subscribe.emplace_back(topic(TopicKind::TeamMessage), std::vector<std::string>{"team_*"});
  } else if (identity == comms::kGameControllerMonitorName) {
    grant.publish = {{topic(TopicKind::NetFaults), none}};
    grant.subscribe.emplace_back(topic(TopicKind::TeamMessage), std::vector<std::string>{"team_*"});
  } else if (identity == comms::kLauncherName || identity == kReaderIdentity) {
    // Monitors and recorders only read; the launcher also pauses the world for a scripted stall.
    if (identity == comms::kLauncherName) grant.publish = {{topic(TopicKind::SimControl), none}};
    for (const auto kind : kTopics) {
      grant.subscribe.emplace_back(topic(kind), none);
      grant.subscribe.emplace_back(topic(kind), std::vector<std::string>{"*"});
    }
  } else if (identity.starts_with(comms::kRobotAgentPrefix)) {
    // "robot_agent/blue/2": its own team's messages, its own camera.
    const std::string rest = identity.substr(comms::kRobotAgentPrefix.size());
    const std::string colour = rest.substr(0, rest.find('/'));
    const std::string player = rest.substr(rest.find('/') + 1);
    grant.publish = {{topic(TopicKind::Command), none}, {topic(TopicKind::TeamMessage), {"team_" + colour}}};
    grant.subscribe.emplace_back(topic(TopicKind::Sensors), std::vector<std::string>{"robot_" + colour + "_" + player});
    grant.subscribe.emplace_back(topic(TopicKind::GameState), none);
    grant.subscribe.emplace_back(topic(TopicKind::TeamMessage), std::vector<std::string>{"team_" + colour});
  }
  return grant;
}

void criteria(std::ostringstream& out, const char* kind,
              const std::vector<std::pair<std::string, std::vector<std::string>>>& entries) {
  for (const auto& [name, partitions] : entries) {
    out << "        <" << kind << ">\n          <topics><topic>" << name << "</topic></topics>\n";
    if (!partitions.empty()) {
      out << "          <partitions>";
      for (const auto& partition : partitions) out << "<partition>" << partition << "</partition>";
      out << "</partitions>\n";
    }
    out << "        </" << kind << ">\n";
  }
}

}  // namespace

std::string_view protection_kind(Protection protection) {
  switch (protection) {
    case Protection::None: return "NONE";
    case Protection::Sign: return "SIGN";
    case Protection::Encrypt: return "ENCRYPT";
  }
  return "NONE";
}

Protection topic_protection(std::string_view name) {
  // The referee's word, the fault plan and the team's radio: small and few, encrypted (a team's
  // tactics are its own). The bulk stream of camera images, the world and the commands: access
  // control only. Signing them would be the choice, but Fast DDS 2.9.1 cannot decode a SIGN
  // payload (every sample is dropped), and encrypting them costs more: the frame rate falls by
  // half instead of a third (docs/security.md has the measurements).
  if (name == comms::topic_name(comms::TopicKind::Sensors) || name == comms::topic_name(comms::TopicKind::World) ||
      name == comms::topic_name(comms::TopicKind::Command)) {
    return Protection::None;
  }
  return Protection::Encrypt;
}

std::vector<std::string> security_identities(const std::vector<std::string>& processes) {
  std::vector<std::string> identities = processes;
  identities.emplace_back(comms::kGameControllerMonitorName);
  identities.emplace_back(comms::kLauncherName);
  identities.emplace_back(kReaderIdentity);
  return identities;
}

std::string governance_xml(int domain) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-Security/20170801/"
         "omg_shared_ca_governance.xsd\">\n"
         "  <domain_access_rules>\n    <domain_rule>\n"
      << "      <domains><id>" << domain << "</id></domains>\n"
      << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
         "      <topic_access_rules>\n";
  for (const auto kind : kTopics) {
    const auto protection = protection_kind(topic_protection(comms::topic_name(kind)));
    out << "        <topic_rule>\n"
        << "          <topic_expression>" << comms::topic_name(kind) << "</topic_expression>\n"
        << "          <enable_discovery_protection>true</enable_discovery_protection>\n"
           "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
           "          <enable_read_access_control>true</enable_read_access_control>\n"
           "          <enable_write_access_control>true</enable_write_access_control>\n"
        << "          <metadata_protection_kind>" << protection << "</metadata_protection_kind>\n"
        << "          <data_protection_kind>" << protection << "</data_protection_kind>\n"
        << "        </topic_rule>\n";
  }
  out << "      </topic_access_rules>\n    </domain_rule>\n  </domain_access_rules>\n</dds>\n";
  return out.str();
}

std::string permissions_xml(const std::vector<std::string>& identities, int domain) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-Security/20170801/"
         "omg_shared_ca_permissions.xsd\">\n"
         "  <permissions>\n";
  for (const auto& identity : identities) {
    const Grant grant = grant_of(identity);
    out << "    <grant name=\"" << comms::identity_file_stem(identity) << "\">\n"
        << "      <subject_name>" << comms::identity_subject(identity) << "</subject_name>\n"
        << "      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2100-01-01T00:00:00</not_after>"
           "</validity>\n"
        << "      <allow_rule>\n        <domains><id>" << domain << "</id></domains>\n";
    criteria(out, "publish", grant.publish);
    criteria(out, "subscribe", grant.subscribe);
    out << "      </allow_rule>\n      <default>DENY</default>\n    </grant>\n";
  }
  out << "  </permissions>\n</dds>\n";
  return out.str();
}

std::optional<std::string> issue_identity(const fs::path& folder, const std::string& identity, const UserCa& ca) {
  const auto files = comms::security_files_in(folder, identity);
  const fs::path log = folder / "openssl.log";
  const fs::path request = folder / (comms::identity_file_stem(identity) + ".csr");
  if (auto error = make_key(files.private_key, log)) return error;
  if (auto error = openssl({"req", "-new", "-key", files.private_key.string(), "-subj",
                            comms::identity_openssl_subject(identity), "-out", request.string()},
                           log)) {
    return error;
  }
  auto error = openssl({"x509", "-req", "-in", request.string(), "-CA", ca.certificate.string(), "-CAkey",
                        ca.key.string(), "-CAcreateserial", "-CAserial", (folder / "ca.srl").string(), "-days", "3650",
                        "-sha256", "-out", files.certificate.string()},
                       log);
  fs::remove(request);
  return error;
}

std::optional<std::string> make_match_security(const fs::path& folder, const std::vector<std::string>& identities,
                                               int domain, const std::optional<UserCa>& user_ca) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return "cannot make " + folder.string() + ": " + ec.message();
  ::chmod(folder.c_str(), 0700);
  const fs::path log = folder / "openssl.log";
  UserCa ca{folder / "ca.pem", folder / "ca.key"};
  if (user_ca) {
    ca.key = user_ca->key;
    fs::copy_file(user_ca->certificate, ca.certificate, fs::copy_options::overwrite_existing, ec);
    if (ec) return "cannot copy the CA certificate " + user_ca->certificate.string() + ": " + ec.message();
  } else {
    if (auto error = make_key(ca.key, log)) return error;
    if (auto error =
            openssl({"req", "-x509", "-new", "-key", ca.key.string(), "-subj", "/O=fourlegs/CN=fourlegs match CA",
                     "-days", "3650", "-sha256", "-out", ca.certificate.string()},
                    log)) {
      return error;
    }
  }
  for (const auto& identity : identities) {
    if (auto error = issue_identity(folder, identity, ca)) return "the identity of " + identity + ": " + *error;
  }
  const fs::path governance = folder / "governance.xml";
  const fs::path permissions = folder / "permissions.xml";
  if (auto error = write_text(governance, governance_xml(domain))) return error;
  if (auto error = write_text(permissions, permissions_xml(identities, domain))) return error;
  if (auto error = sign(governance, folder / "governance.p7s", ca, log)) return "signing the governance: " + *error;
  if (auto error = sign(permissions, folder / "permissions.p7s", ca, log)) return "signing the permissions: " + *error;
  fs::remove(log, ec);
  return std::nullopt;
}

}  // namespace fourlegs::runtime
