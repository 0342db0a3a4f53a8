// The shared-secret handshake (docs/protocol.md, "The shared-secret
// handshake"). A daemon that listens beyond loopback must be given a
// secret; every connection then proves it holds the secret, by an
// HMAC-SHA256 of a fresh random challenge, before anything it sends is
// evaluated. The secret itself never crosses the wire.
#pragma once

#include <chrono>
#include <string>
#include <system_error>

namespace appcom {

class Connection;
struct Frame;

inline constexpr char kChallengeWord[] = "AUTH-challenge";
inline constexpr char kResponseWord[] = "AUTH-response";
inline constexpr char kAcceptedWord[] = "AUTH-ok";
inline constexpr std::size_t kMinSecretBytes = 16;

// Reads the secret from path: a regular file with no permission bits for
// group or others (0600 or 0400), at least 16 bytes once one trailing
// newline is dropped. False with err naming the file and what is wrong.
bool load_secret(const std::string& path, std::string& secret, std::string& err);

// True when every address host resolves to is in 127.0.0.0/8 or is ::1
// ("localhost", "127.0.0.1", "::1"): the addresses that need no secret.
// A name that does not resolve is not loopback; unresolved (if given) then
// receives the resolver's reason ("Name or service not known").
bool is_loopback_host(const std::string& host, std::string* unresolved = nullptr);

// 32 random bytes from the system's generator, as 64 lowercase hex digits.
std::string make_challenge();
// Hex HMAC-SHA256(secret, "appcom-auth-v1 " + challenge).
std::string auth_response(const std::string& secret, const std::string& challenge);

// Server side: the challenge frame to send first, and the check of the
// first frame that comes back (constant-time comparison).
Frame challenge_frame(const std::string& challenge);
bool response_ok(const Frame& f, const std::string& secret, const std::string& challenge);
Frame accepted_frame();

// Client side, blocking: waits for the challenge, answers it, waits for
// AUTH-ok. Errors: the connection's own (closed, timeout); why (if given)
// receives a sentence, e.g. "the server refused the secret".
std::error_code authenticate(Connection& c, const std::string& secret, std::chrono::milliseconds timeout,
                             std::string* why = nullptr);

}  // namespace appcom
