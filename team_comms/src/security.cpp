#include <fourlegs/comms/security.hpp>

#include <fourlegs/comms/identity.hpp>

#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <utility>
#include <vector>

namespace fourlegs::comms {

namespace fs = std::filesystem;

std::string identity_file_stem(const std::string& identity) {
  std::string stem = identity;
  for (char& c : stem) {
    if (c == '/') c = '_';
  }
  return stem;
}

namespace {

// The subject's attributes, most significant first (O, then OU when there is one, then CN).
std::vector<std::pair<std::string, std::string>> subject_attributes(const std::string& identity) {
  std::vector<std::pair<std::string, std::string>> attributes{{"O", "fourlegs"}};
  if (identity == kToolReaderName) attributes.emplace_back("OU", kToolReaderUnit);
  attributes.emplace_back("CN", identity_file_stem(identity));
  return attributes;
}

}  // namespace

std::string identity_subject(const std::string& identity) {
  const auto attributes = subject_attributes(identity);
  std::string subject;
  for (const auto& [key, value] : attributes) {
    subject = key + "=" + value + (subject.empty() ? "" : "," + subject);  // least significant first
  }
  return subject;
}

std::string identity_openssl_subject(const std::string& identity) {
  std::string subject;
  for (const auto& [key, value] : subject_attributes(identity)) subject += "/" + key + "=" + value;
  return subject;
}

SecurityFiles security_files_in(const fs::path& folder, const std::string& identity) {
  const std::string stem = identity_file_stem(identity);
  return {.ca_certificate = folder / "ca.pem",
          .certificate = folder / (stem + ".pem"),
          .private_key = folder / (stem + ".key"),
          .governance = folder / "governance.p7s",
          .permissions = folder / "permissions.p7s"};
}

std::optional<CertifiedPrefix> certified_prefix(const fs::path& certificate) {
  const std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(certificate.c_str(), "r"), &std::fclose);
  if (!file) return std::nullopt;
  const std::unique_ptr<X509, void (*)(X509*)> cert(PEM_read_X509(file.get(), nullptr, nullptr, nullptr), &X509_free);
  if (!cert) return std::nullopt;
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  if (X509_NAME_digest(X509_get_subject_name(cert.get()), EVP_sha256(), digest.data(), &length) != 1 || length < 6) {
    return std::nullopt;
  }
  // The digest shifted right by one bit behind a leading 1.
  CertifiedPrefix prefix{};
  prefix[0] = static_cast<std::uint8_t>(0x80u | (digest[0] >> 1));
  for (std::size_t i = 1; i < prefix.size(); ++i) {
    prefix[i] = static_cast<std::uint8_t>(((digest[i - 1] << 7) | (digest[i] >> 1)) & 0xffu);
  }
  return prefix;
}

std::optional<std::string> check_security_files(const SecurityFiles& files) {
  const std::pair<const fs::path*, const char*> needed[] = {
      {&files.ca_certificate, "the match's CA certificate"},   {&files.certificate, "this participant's certificate"},
      {&files.private_key, "this participant's private key"},  {&files.governance, "the signed governance document"},
      {&files.permissions, "the signed permissions document"},
  };
  for (const auto& [path, what] : needed) {
    if (!std::ifstream(*path)) return "cannot read " + path->string() + " (" + what + ")";
  }
  return std::nullopt;
}

void add_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& files) {
  auto file = [](const fs::path& path) { return "file://" + fs::absolute(path).string(); };
  auto& properties = qos.properties().properties();
  properties.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  properties.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", file(files.ca_certificate));
  properties.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", file(files.certificate));
  properties.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", file(files.private_key));
  properties.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  properties.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", file(files.ca_certificate));
  properties.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", file(files.governance));
  properties.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", file(files.permissions));
  properties.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace fourlegs::comms
