#pragma once
// DDS Security for a participant (docs/security.md): the builtin plugins of Fast DDS (PKI-DH
// authentication, Access-Permissions, AES-GCM-GMAC), configured from one participant's files.

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace fourlegs::comms {

// One participant's credentials and the match's signed documents.
struct SecurityFiles {
  std::filesystem::path ca_certificate;  // the identity CA, also the permissions CA
  std::filesystem::path certificate;     // this participant's identity, signed by the CA
  std::filesystem::path private_key;     // its key (mode 0600)
  std::filesystem::path governance;      // the match's governance, signed by the CA (S/MIME)
  std::filesystem::path permissions;     // the grants of every identity, signed by the CA
};

// The files of `identity` ("robot_agent/blue/2") in a match's security folder (the launcher's
// layout: ca.pem, governance.p7s, permissions.p7s, and <file stem>.pem / .key per identity).
SecurityFiles security_files_in(const std::filesystem::path& folder, const std::string& identity);
// The subject of an identity's certificate: CN is the file stem ("robot_agent_blue_2", a '/' is
// a separator in OpenSSL's -subj), O is "fourlegs". As the permissions name it,
// "CN=...,O=fourlegs"; as OpenSSL's -subj takes it, "/O=fourlegs/CN=...".
//
// kToolReaderName's subject also has OU=kToolReaderUnit, chosen so that its certified prefix
// (below) is lower than every other identity's: a DDS Security participant begins the
// authentication handshake only with participants of a higher GUID, and Cyclone DDS 0.10 can
// take part only in handshakes it begins. Fast DDS 2.9.1 begins every handshake with
// DH+MODP-2048-256, encoding the DH key in a way Cyclone 0.10 cannot parse ("Failed to
// convert octet sequence to ASN1 integer"); as the replier it follows the beginner's
// ECDH+prime256v1-CEUM, which both parse. The unit was found by trying "reader 0", "reader 1",
// ... until the SHA-256 of the subject began with two zero bytes (prefix 80 00 ...).
inline constexpr std::string_view kToolReaderUnit = "reader 36286";
std::string identity_subject(const std::string& identity);
std::string identity_openssl_subject(const std::string& identity);
// "robot_agent/blue/2" -> "robot_agent_blue_2".
std::string identity_file_stem(const std::string& identity);

// The first 6 bytes of the GUID prefix of any participant authenticated with `certificate`: DDS
// Security 1.1, 9.3.3, makes them a 1 bit and 47 bits of the SHA-256 of the certificate's
// subject name. So a reader can tell which identity a secure participant proved it has.
// Nullopt when the file cannot be read as a certificate.
using CertifiedPrefix = std::array<std::uint8_t, 6>;
std::optional<CertifiedPrefix> certified_prefix(const std::filesystem::path& certificate);

// The first file that is missing or unreadable, named with what it is for.
std::optional<std::string> check_security_files(const SecurityFiles& files);
// Turns the builtin plugins on in `qos` with these files.
void add_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& files);

}  // namespace fourlegs::comms
