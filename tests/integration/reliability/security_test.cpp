// The shared-secret handshake with real daemons: listening beyond loopback
// needs a secret, a secret file others can read is refused, and a
// connection that does not prove it holds the secret has nothing it sends
// evaluated. asnd hands the secret to the registries it starts.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/stat.h>

#include "appcom/secret.hpp"
#include "rel.hpp"
#include "support/agent_client.hpp"

using asn::test::AgentClient;
using asn::test::ChildProcess;
using asn::test::Reply;

namespace {

const std::string kSecret = "correct horse battery staple";

std::string secret_file(const rel::TempDir& dir, const std::string& text, mode_t mode, const std::string& name = "secret") {
  std::string path = dir.write(name, text);
  chmod(path.c_str(), mode);
  return path;
}

// A client that has passed the handshake (or REQUIREs trying).
std::unique_ptr<AgentClient> authenticated(std::uint16_t port, const std::string& secret = kSecret) {
  auto c = std::make_unique<AgentClient>("127.0.0.1", port);
  std::string why;
  INFO(why);
  REQUIRE_FALSE(appcom::authenticate(c->connection(), secret, std::chrono::seconds(30), &why));
  return c;
}

}  // namespace

TEST_CASE("listening beyond loopback without a secret, or with a secret others can read, is refused") {
  rel::TempDir dir;
  std::string err;
  CHECK(asn::test::run_to_completion({rel::bin("asnr"), "--name", "d", "--listen", "0.0.0.0:0"}, &err) == 2);
  CHECK(err.find("listening on 0.0.0.0:0, beyond loopback, needs --secret-file FILE") != std::string::npos);
  CHECK(asn::test::run_to_completion({rel::bin("asnd"), "--foreground", "--listen", "0.0.0.0:0"}, &err) == 2);
  CHECK(err.find("listening on 0.0.0.0:0, beyond loopback, needs --secret-file FILE") != std::string::npos);

  std::string loose = secret_file(dir, kSecret, 0644, "loose");
  for (const std::string& prog : {std::string("asnr"), std::string("asnd")}) {
    std::vector<std::string> argv = prog == "asnr"
        ? std::vector<std::string>{rel::bin("asnr"), "--name", "d", "--listen", "0.0.0.0:0", "--secret-file", loose}
        : std::vector<std::string>{rel::bin("asnd"), "--foreground", "--listen", "0.0.0.0:0", "--secret-file", loose};
    CHECK(asn::test::run_to_completion(argv, &err) == 2);
    INFO(err);
    CHECK(err.find("has mode 0644: it must be readable by its owner only (chmod 600 " + loose + ")") != std::string::npos);
  }
  std::string shortish = secret_file(dir, "tiny\n", 0600, "short");
  CHECK(asn::test::run_to_completion({rel::bin("asnr"), "--name", "d", "--secret-file", shortish}, &err) == 2);
  CHECK(err.find("holds 4 bytes: a secret needs at least 16") != std::string::npos);
  CHECK(asn::test::run_to_completion({rel::bin("asnr"), "--name", "d", "--secret-file", dir / "missing"}, &err) == 2);
  CHECK(err.find("cannot read secret file") != std::string::npos);
}

TEST_CASE("a --listen name that does not resolve is refused for that, not for a missing secret") {
  rel::TempDir dir;
  std::string secret = secret_file(dir, kSecret, 0600);
  std::string err, with_secret;
  // asnd says what it says with a secret: the name is the mistake, and a secret would not mend it.
  CHECK(asn::test::run_to_completion({rel::bin("asnd"), "--foreground", "--listen", "no-such-host.invalid:0"}, &err) ==
        1);
  INFO(err);
  CHECK(err.find("asnd: cannot listen on no-such-host.invalid:0: ") == 0);
  CHECK(err.find("needs --secret-file") == std::string::npos);
  CHECK(asn::test::run_to_completion({rel::bin("asnd"), "--foreground", "--listen", "no-such-host.invalid:0",
                                      "--secret-file", secret},
                                     &with_secret) == 1);
  CHECK(with_secret == err);
  CHECK(asn::test::run_to_completion({rel::bin("asnr"), "--name", "d", "--listen", "no-such-host.invalid:0"}, &err) ==
        2);
  CHECK(err.find("asnr: cannot listen on no-such-host.invalid:0: ") == 0);
  CHECK(err.find("needs --secret-file") == std::string::npos);
  // "*", every address, is beyond loopback as before.
  CHECK(asn::test::run_to_completion({rel::bin("asnd"), "--foreground", "--listen", "*:0"}, &err) == 2);
  CHECK(err.find("asnd: listening on *:0, beyond loopback, needs --secret-file FILE") == 0);
  std::string why;
  CHECK_FALSE(appcom::is_loopback_host("no-such-host.invalid", &why));
  CHECK_FALSE(why.empty());
  why.clear();
  CHECK_FALSE(appcom::is_loopback_host("*", &why));
  CHECK(why.empty());
}

TEST_CASE("asnr with a secret evaluates nothing from a connection until it proves it holds the secret") {
  rel::TempDir keys;
  std::string secret = secret_file(keys, kSecret + "\n", 0600);
  rel::Asnr reg({"--listen", "0.0.0.0:0", "--secret-file", secret, "--frame-timeout", "1"});
  auto good = authenticated(reg.port);
  REQUIRE(good->request(1, "ASNR-register-unregistered-agent").ok);

  {  // Straight to a command, no handshake: closed, nothing evaluated.
    AgentClient rude("127.0.0.1", reg.port);
    rude.send_request(5, "ASNR-register-sensor intruder T");
    CHECK(rel::eventually([&] { rude.pump(std::chrono::milliseconds(50)); return rude.closed(); }));
  }
  {  // The wrong secret.
    AgentClient wrong("127.0.0.1", reg.port);
    std::string why;
    CHECK(appcom::authenticate(wrong.connection(), "not the secret at all, no", std::chrono::seconds(30), &why));
    CHECK(why.find("refused the secret") != std::string::npos);
  }
  {  // Saying nothing at all: dropped at the frame timeout.
    rel::RawSocket mute(reg.port);
    CHECK(mute.closed_by_peer(std::chrono::milliseconds(10000)));
  }
  CHECK(good->request(1, "llength [ASNR-list-agents]").text == "1");
  auto second = authenticated(reg.port);
  CHECK(second->request(2, "ASNR-register-sensor door T").ok);
  std::string log = reg.plog();
  CHECK(log.find("did not prove it holds the secret") != std::string::npos);
  CHECK(log.find("did not answer the secret's challenge within the frame timeout") != std::string::npos);
}

TEST_CASE("asnd with a secret: only proven connections are served, and its registries share the secret") {
  rel::TempDir keys;
  std::string secret = secret_file(keys, kSecret, 0600);
  rel::Asnd d({"--secret-file", secret, "--listen", "0.0.0.0:0"});
  {
    AgentClient rude("127.0.0.1", d.port);
    rude.send_request(0, "ASND-registry-info dude");
    CHECK(rel::eventually([&] { rude.pump(std::chrono::milliseconds(50)); return rude.closed(); }));
  }
  auto a = authenticated(d.port);
  Reply r = a->request(0, "ASND-registry-info dude", std::chrono::seconds(30));
  INFO(r.text);
  REQUIRE(r.ok);  // the spawned registry passed the handshake on its channel to call back
  auto port = static_cast<std::uint16_t>(std::stoi(r.text.substr(r.text.rfind(' ') + 1)));
  {
    AgentClient rude("127.0.0.1", port);
    rude.send_request(1, "ASNR-register-unregistered-agent");
    CHECK(rel::eventually([&] { rude.pump(std::chrono::milliseconds(50)); return rude.closed(); }));
  }
  auto agent = authenticated(port);
  CHECK(agent->request(1, "ASNR-register-unregistered-agent").ok);
  CHECK(agent->request(1, "ASNR-spread-for 2").text == "2");
  CHECK(d.log().find("refused: it did not prove it holds the secret") != std::string::npos);
  std::string row = a->request(0, "ASND-list").text;
  kill(static_cast<pid_t>(std::stol(row.substr(row.rfind(' ') + 1))), SIGTERM);
}

TEST_CASE("asnd closes a connection that leaves the secret's challenge unanswered, in the words of the docs") {
  rel::TempDir keys;
  std::string secret = secret_file(keys, kSecret, 0600);
  rel::Asnd d({"--secret-file", secret, "--frame-timeout", "1"});
  rel::RawSocket silent(d.port);
  REQUIRE(silent.fd >= 0);
  CHECK(silent.closed_by_peer(std::chrono::milliseconds(60000)));
  CHECK(rel::eventually([&] {
    return d.log().find("refused: it did not answer the secret's challenge within the frame timeout") !=
           std::string::npos;
  }));
}

TEST_CASE("the handshake's response is the HMAC-SHA256 of the challenge, compared in full") {
  std::string c1 = appcom::make_challenge(), c2 = appcom::make_challenge();
  CHECK(c1.size() == 64);
  CHECK(c1 != c2);
  // Worked out independently (Python's hmac module) for docs/protocol.md's example.
  CHECK(appcom::auth_response(kSecret, std::string(64, '0')) ==
        "0936a3daa166f92cb793a5c39fb5daa80fb60a7c11a6e486ab42846009fbf2d3");
  std::string r = appcom::auth_response(kSecret, c1);
  CHECK(r.size() == 64);
  CHECK(r != appcom::auth_response(kSecret, c2));
  CHECK(r != appcom::auth_response(kSecret + "x", c1));
  appcom::Frame f;
  f.payload = std::string(appcom::kResponseWord) + " " + r;
  CHECK(appcom::response_ok(f, kSecret, c1));
  f.payload.back() = f.payload.back() == '0' ? '1' : '0';
  CHECK_FALSE(appcom::response_ok(f, kSecret, c1));
  f.payload = std::string(appcom::kResponseWord) + " " + r.substr(0, 63);
  CHECK_FALSE(appcom::response_ok(f, kSecret, c1));
  CHECK(appcom::is_loopback_host("127.0.0.1"));
  CHECK(appcom::is_loopback_host("::1"));
  CHECK_FALSE(appcom::is_loopback_host("0.0.0.0"));
  CHECK_FALSE(appcom::is_loopback_host(""));
  CHECK_FALSE(appcom::is_loopback_host("no-such-host.invalid"));
}

TEST_CASE("loopback is judged by the address a host resolves to, not by its spelling") {
  // 2130706433 is 127.0.0.1 written as one number, as the C library reads it.
  CHECK(appcom::is_loopback_host("2130706433"));
  rel::Asnd d({"--listen", "2130706433:0"});
  CHECK(d.port != 0);
  rel::Asnr reg({"--listen", "2130706433:0"});
  AgentClient c("127.0.0.1", reg.port);
  CHECK(c.request(1, "ASNR-register-unregistered-agent").ok);
  // 2130706432 + 2^24 is 128.0.0.0, beyond loopback.
  std::string err;
  CHECK(asn::test::run_to_completion({rel::bin("asnd"), "--foreground", "--listen", "2147483648:0"}, &err) == 2);
  CHECK(err.find("beyond loopback, needs --secret-file FILE") != std::string::npos);
}

TEST_CASE("a spawn template passes asnd's secret with {secret-file}, so a registry beyond loopback calls back") {
  rel::TempDir keys;
  std::string secret = secret_file(keys, kSecret, 0600);
  // ssh's stand-in: drops the host and runs the rest here, as ssh would run it there.
  std::string ssh = keys.write("ssh-here", "#!/bin/sh\nshift\nexec \"$@\"\n");
  chmod(ssh.c_str(), 0755);
  std::string conf = keys.write("dudes.conf",
                                "registry far-* on render-3\n"
                                "spawn render-3 " + ssh + " {host} {asnr} --name {name} --daemon {daemon}"
                                " --listen 0.0.0.0:0 --secret-file {secret-file}\n"
                                "advertise 127.0.0.1\n");
  rel::Asnd d({"--secret-file", secret, "--listen", "0.0.0.0:0", "--config", conf});
  auto a = authenticated(d.port);
  Reply r = a->request(0, "ASND-registry-info far-1", std::chrono::seconds(30));
  INFO(r.text << "\n" << d.log());
  REQUIRE(r.ok);
  CHECK(d.log().find("--listen 0.0.0.0:0 --secret-file " + secret) != std::string::npos);
  auto port = static_cast<std::uint16_t>(std::stoi(r.text.substr(r.text.rfind(' ') + 1)));
  auto agent = authenticated(port);
  CHECK(agent->request(1, "ASNR-register-unregistered-agent").ok);
  std::string row = a->request(0, "ASND-list").text;
  kill(static_cast<pid_t>(std::stol(row.substr(row.rfind(' ') + 1))), SIGTERM);
}

TEST_CASE("a template that passes {secret-file} to an asnd without one stops it at start-up") {
  rel::TempDir dir;
  std::string err;
  std::string own = dir.write("own.conf", "registry * on farm\nspawn farm ssh {host} asnr --secret-file {secret-file}\n");
  CHECK(asn::test::run_to_completion({rel::bin("asnd"), "--foreground", "--listen", "127.0.0.1:0", "--config", own},
                                     &err) == 2);
  CHECK(err.find("asnd: the spawn line for farm in " + own + " passes {secret-file}, and asnd has no --secret-file") ==
        0);
  // The default command for other hosts listens beyond loopback, so it passes the secret too.
  std::string plain = dir.write("plain.conf", "registry * on farm\n");
  CHECK(asn::test::run_to_completion({rel::bin("asnd"), "--foreground", "--listen", "127.0.0.1:0", "--config", plain},
                                     &err) == 2);
  CHECK(err.find("asnd: the default spawn command, which registries on farm take, passes {secret-file}") == 0);
}
