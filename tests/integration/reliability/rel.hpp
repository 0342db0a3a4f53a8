// Real daemons for the reliability tests: an asnr or an asnd on an
// ephemeral port with its logs in a fresh directory, raw sockets for
// sending what no well-behaved peer would, and polling without timing.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "support/process.hpp"

namespace rel {

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "asn-rel-").string() + std::string(6, 'X');
    path = mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
  std::string slurp(const std::string& name) const {
    std::ifstream in(path / name);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

inline std::string bin(const std::string& program) { return std::string(ASN_BIN_DIR) + "/" + program; }

// Polls cond every 20 ms until it holds or `limit` passes; returns its last value.
inline bool eventually(const std::function<bool()>& cond, std::chrono::seconds limit = std::chrono::seconds(60)) {
  auto end = std::chrono::steady_clock::now() + limit;
  while (!cond()) {
    if (std::chrono::steady_clock::now() > end) return cond();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

// asnr --name NAME on 127.0.0.1:0 with its process log in asnr.log.
struct Asnr {
  TempDir dir;
  std::unique_ptr<asn::test::ChildProcess> proc;
  std::uint16_t port = 0;
  explicit Asnr(std::vector<std::string> extra = {}, const std::string& name = "dude") {
    std::vector<std::string> argv{bin("asnr"), "--name", name, "--listen", "127.0.0.1:0",
                                  "--log-dir", dir / "logs", "--log", dir / "asnr.log"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    proc = std::make_unique<asn::test::ChildProcess>(argv);
    port = proc->wait_for_port();
  }
  std::string plog() const { return dir.slurp("asnr.log"); }
};

// asnd --foreground on 127.0.0.1:0, spawning the real asnr, logs in dir.
struct Asnd {
  TempDir dir;
  std::unique_ptr<asn::test::ChildProcess> proc;
  std::uint16_t port = 0;
  explicit Asnd(std::vector<std::string> extra = {}) {
    std::vector<std::string> argv{bin("asnd"), "--foreground", "--listen", "127.0.0.1:0",
                                  "--log", dir / "asnd.log", "--log-dir", dir / "logs",
                                  "--asnr", bin("asnr")};
    argv.insert(argv.end(), extra.begin(), extra.end());
    proc = std::make_unique<asn::test::ChildProcess>(argv);
    std::string line = proc->read_line();
    auto colon = line.rfind(':');
    if (colon == std::string::npos) throw std::runtime_error("asnd printed no address: \"" + line + "\"");
    port = static_cast<std::uint16_t>(std::stoi(line.substr(colon + 1)));
  }
  std::string log() const { return dir.slurp("asnd.log"); }
};

// A plain blocking TCP socket to 127.0.0.1:port, for bytes no client would send.
struct RawSocket {
  int fd = -1;
  explicit RawSocket(std::uint16_t port) {
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      ::close(fd);
      fd = -1;
    }
  }
  ~RawSocket() {
    if (fd >= 0) ::close(fd);
  }
  RawSocket(const RawSocket&) = delete;
  RawSocket& operator=(const RawSocket&) = delete;
  bool put(const std::string& bytes) {
    return ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(bytes.size());
  }
  // True once the peer has closed its end (read gives 0 or an error), waiting up to `limit`.
  bool closed_by_peer(std::chrono::milliseconds limit) {
    timeval tv{static_cast<time_t>(limit.count() / 1000), static_cast<suseconds_t>(limit.count() % 1000 * 1000)};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    char buf[4096];
    for (;;) {
      ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n > 0) continue;  // an error reply; keep reading until the end
      return n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK);
    }
  }
};

}  // namespace rel
