#include "appcom/secret.hpp"
#include "appcom/text_file.hpp"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <openssl/rand.h>
#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "appcom/connection.hpp"
#include "appcom/errors.hpp"
#include "appcom/frame.hpp"

namespace appcom {
namespace {

std::string hex(const unsigned char* p, std::size_t n) {
  static const char digits[] = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    out += digits[p[i] >> 4];
    out += digits[p[i] & 15];
  }
  return out;
}

std::string word_frame_payload(const char* word, const std::string& value) { return std::string(word) + " " + value; }

}  // namespace

bool load_secret(const std::string& path, std::string& secret, std::string& err) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) {
    err = "cannot read secret file " + path + ": " + std::strerror(errno);
    return false;
  }
  if (!S_ISREG(st.st_mode)) {
    err = "secret file " + path + " is not a regular file";
    return false;
  }
  if ((st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    err = "secret file " + path + " has mode " + mode +
          ": it must be readable by its owner only (chmod 600 " + path + ")";
    return false;
  }
  std::string text, why;
  if (!read_text_file(path, text, why)) {
    err = "cannot read secret file " + path + ": " + why;
    return false;
  }
  if (!text.empty() && text.back() == '\n') text.pop_back();
  if (text.size() < kMinSecretBytes) {
    err = "secret file " + path + " holds " + std::to_string(text.size()) + " bytes: a secret needs at least " +
          std::to_string(kMinSecretBytes);
    return false;
  }
  secret = std::move(text);
  return true;
}

// By the addresses the name resolves to, not by its spelling: "127.example.org" may be anywhere,
// and a host name the hosts file puts on 127.0.1.1 is on loopback.
bool is_loopback_host(const std::string& host, std::string* unresolved) {
  addrinfo hints{};
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (host.empty() || host == "*") return false;  // every address
  const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0) {
    if (unresolved) *unresolved = rc == EAI_SYSTEM ? std::strerror(errno) : gai_strerror(rc);
    return false;
  }
  bool loopback = true;
  for (addrinfo* ai = found; ai != nullptr; ai = ai->ai_next) {
    if (ai->ai_family == AF_INET) {
      loopback = loopback && (ntohl(reinterpret_cast<sockaddr_in*>(ai->ai_addr)->sin_addr.s_addr) >> 24) == 127;
    } else {
      loopback = loopback && ai->ai_family == AF_INET6 &&
                 IN6_IS_ADDR_LOOPBACK(&reinterpret_cast<sockaddr_in6*>(ai->ai_addr)->sin6_addr);
    }
  }
  freeaddrinfo(found);
  return loopback;
}

std::string make_challenge() {
  unsigned char b[32];
  if (RAND_bytes(b, sizeof b) != 1) std::abort();  // no randomness: no safe handshake at all
  return hex(b, sizeof b);
}

std::string auth_response(const std::string& secret, const std::string& challenge) {
  const std::string msg = "appcom-auth-v1 " + challenge;
  unsigned char mac[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  HMAC(EVP_sha256(), secret.data(), static_cast<int>(secret.size()),
       reinterpret_cast<const unsigned char*>(msg.data()), msg.size(), mac, &len);
  return hex(mac, len);
}

Frame challenge_frame(const std::string& challenge) {
  Frame f;
  f.flags = kString;
  f.payload = word_frame_payload(kChallengeWord, challenge);
  return f;
}

bool response_ok(const Frame& f, const std::string& secret, const std::string& challenge) {
  const std::string want = word_frame_payload(kResponseWord, auth_response(secret, challenge));
  return f.payload.size() == want.size() && !f.has(kReply) &&
         CRYPTO_memcmp(f.payload.data(), want.data(), want.size()) == 0;
}

Frame accepted_frame() {
  Frame f;
  f.flags = kString;
  f.payload = kAcceptedWord;
  return f;
}

std::error_code authenticate(Connection& c, const std::string& secret, std::chrono::milliseconds timeout,
                             std::string* why) {
  auto say = [why](const std::string& s) {
    if (why) *why = s;
  };
  Frame f;
  if (auto ec = c.receive(f, timeout)) {
    say("no challenge from " + c.peer() + ": " + c.describe(ec));
    return ec;
  }
  const std::string prefix = std::string(kChallengeWord) + " ";
  if (f.payload.rfind(prefix, 0) != 0) {
    say(c.peer() + " sent no challenge: it may not expect a secret");
    c.close();
    return errc::connection_closed;
  }
  Frame r;
  r.flags = kString;
  r.payload = word_frame_payload(kResponseWord, auth_response(secret, f.payload.substr(prefix.size())));
  if (auto ec = c.send(r)) {
    say(c.describe(ec));
    return ec;
  }
  if (auto ec = c.receive(f, timeout)) {
    say("the server at " + c.peer() + " refused the secret");
    return ec;
  }
  if (f.payload != kAcceptedWord) {
    say("the server at " + c.peer() + " refused the secret: " + f.payload);
    c.close();
    return errc::connection_closed;
  }
  return {};
}

}  // namespace appcom
