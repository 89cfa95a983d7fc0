#pragma once
// The security folder of a match (docs/security.md): one CA, one identity per process, the
// governance and the permissions, signed by the CA, made by the launcher with Debian's OpenSSL.

#include <fourlegs/comms/identity.hpp>
#include <fourlegs/comms/security.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fourlegs::runtime {

// A CA the user brings (a match across hosts): its certificate and private key.
struct UserCa {
  std::filesystem::path certificate;
  std::filesystem::path key;
};

// How each topic's samples are protected (governance data_protection_kind): chosen from the
// measurements in docs/security.md.
enum class Protection : std::uint8_t { None, Sign, Encrypt };
std::string_view protection_kind(Protection protection);  // "NONE", "SIGN", "ENCRYPT"
Protection topic_protection(std::string_view topic);

// The identities of a match: every process, the controller's instrument, the launcher, and
// kReaderIdentity for tools that only read (the interop reader, a monitor on another host).
inline constexpr const char* kReaderIdentity = comms::kToolReaderName.data();
std::vector<std::string> security_identities(const std::vector<std::string>& processes);

// The documents, before signing. `domain`: the match's DDS domain.
std::string governance_xml(int domain);
std::string permissions_xml(const std::vector<std::string>& identities, int domain);

// Makes `folder` (mode 0700): ca.pem (and ca.key, 0600, unless `ca` is the user's), a
// certificate and a key (0600) per identity, governance.p7s and permissions.p7s. The error names
// the step and OpenSSL's message.
std::optional<std::string> make_match_security(const std::filesystem::path& folder,
                                               const std::vector<std::string>& identities, int domain,
                                               const std::optional<UserCa>& ca);
// Issues one identity's certificate and key in `folder` with the CA's key (another host's robot).
std::optional<std::string> issue_identity(const std::filesystem::path& folder, const std::string& identity,
                                          const UserCa& ca);

}  // namespace fourlegs::runtime
