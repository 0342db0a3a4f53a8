// Two real processes exchanging frames over loopback: this test and an
// appcom-echo-peer it starts with fork+exec.
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <memory>

#include "appcom/connection.hpp"
#include "appcom/errors.hpp"
#include "appcom/listener.hpp"

using namespace appcom;
using namespace std::chrono_literals;

namespace {

// Starts the echo peer against the listener and accepts its connection.
struct Peer {
  pid_t pid = -1;
  int err_fd = -1;  // the peer's stderr
  std::unique_ptr<Connection> conn;

  explicit Peer(Listener& l) {
    std::string bin = std::string(ASN_BIN_DIR) + "/appcom-echo-peer";
    std::string addr = "127.0.0.1:" + std::to_string(l.port());
    int fds[2];
    REQUIRE(pipe(fds) == 0);
    pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      dup2(fds[1], 2);
      ::close(fds[0]);
      ::close(fds[1]);
      execl(bin.c_str(), bin.c_str(), addr.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    ::close(fds[1]);
    err_fd = fds[0];
    pollfd p{l.fd(), POLLIN, 0};
    REQUIRE(poll(&p, 1, 10000) == 1);
    std::error_code ec;
    conn = l.accept(ec);
    REQUIRE(conn);
  }
  // The peer's exit status once our side has closed.
  int finish() {
    conn->close();
    int st = 0;
    REQUIRE(waitpid(pid, &st, 0) == pid);
    pid = -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  }
  std::string stderr_text() {
    std::string s;
    char b[512];
    ssize_t n;
    while ((n = ::read(err_fd, b, sizeof b)) > 0) s.append(b, static_cast<std::size_t>(n));
    return s;
  }
  ~Peer() {
    if (err_fd >= 0) ::close(err_fd);
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
};

}  // namespace

TEST_CASE("two processes: 100,000 frames with no loss, duplication or reordering") {
  std::error_code ec;
  auto l = Listener::listen("127.0.0.1", 0, ec);
  REQUIRE(l);
  Peer peer(*l);
  const std::uint32_t total = 100000;
  std::uint32_t sent = 0, received = 0;
  bool ok = true;
  // Keep a bounded window in flight so both directions stay busy.
  while (received < total) {
    while (sent < total && sent - received < 2000) {
      Frame f;
      f.flags = kNonBlocking | kString;
      f.source = sent % 7;
      f.destination = sent % 11;
      f.seq = sent + 1;
      f.payload = "message " + std::to_string(sent);
      REQUIRE(!peer.conn->send(f));
      ++sent;
    }
    Frame got;
    REQUIRE(!peer.conn->receive(got, 10s));
    // Counted, not REQUIREd per frame, to keep the assertion count readable.
    ok = ok && got.seq == received + 1 && got.payload == "message " + std::to_string(received) &&
         got.source == received % 7 && got.destination == received % 11;
    ++received;
  }
  REQUIRE(ok);
  REQUIRE(received == total);
  Frame extra;
  REQUIRE(peer.conn->receive(extra, 100ms) == errc::receive_timeout);
  REQUIRE(peer.finish() == 0);
  REQUIRE(peer.stderr_text().empty());
}

TEST_CASE("two processes: requests get their own replies back") {
  std::error_code ec;
  auto l = Listener::listen("127.0.0.1", 0, ec);
  REQUIRE(l);
  Peer peer(*l);
  for (int i = 0; i < 1000; ++i) {
    Frame q;
    q.flags = kString | kBlocking;
    q.source = 3;
    q.destination = 4;
    q.payload = "question " + std::to_string(i);
    Frame reply;
    REQUIRE(!peer.conn->request(q, reply, 10s));
    REQUIRE(reply.has(kReply));
    REQUIRE(reply.payload == q.payload);
    REQUIRE(reply.source == 4);
    REQUIRE(reply.destination == 3);
  }
  REQUIRE(peer.conn->pending().empty());
  REQUIRE(peer.finish() == 0);
}

TEST_CASE("two processes: a bad stream makes the peer exit with a message") {
  std::error_code ec;
  auto l = Listener::listen("127.0.0.1", 0, ec);
  REQUIRE(l);
  Peer peer(*l);
  const char junk[] = "this is not appcom";
  REQUIRE(::write(peer.conn->fd(), junk, sizeof junk - 1) == static_cast<ssize_t>(sizeof junk - 1));
  int st = 0;
  REQUIRE(waitpid(peer.pid, &st, 0) == peer.pid);
  peer.pid = -1;
  REQUIRE(WIFEXITED(st));
  REQUIRE(WEXITSTATUS(st) == 1);
  std::string text = peer.stderr_text();
  INFO(text);
  REQUIRE(text.find("appcom-echo-peer: appcom: stream from 127.0.0.1:" + std::to_string(l->port()) +
                    " is not appcom (bad magic): first byte 0x74, expected 0x41") != std::string::npos);
}
