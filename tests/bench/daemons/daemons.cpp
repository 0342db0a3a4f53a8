#include "daemons.hpp"

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "appcom/connection.hpp"

namespace asn::bench {

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

void result(const std::string& key, double value) {
  std::printf("result %s %.6g\n", key.c_str(), value);
  std::fflush(stdout);
}

void die(const std::string& what) {
  std::fprintf(stderr, "bench: %s\n", what.c_str());
  std::exit(1);
}

namespace {

// A port nobody listens on now: bind to port 0, read it back, close.
std::uint16_t free_port() {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0)
    die("cannot find a free port");
  close(fd);
  return ntohs(a.sin_port);
}

std::unique_ptr<appcom::Connection> connect(std::uint16_t port) {
  std::error_code ec;
  std::string why;
  auto c = appcom::Connection::connect("127.0.0.1", port, std::chrono::seconds(5), ec, &why);
  if (!c) die(why);
  return c;
}

}  // namespace

Asnd::Asnd() {
  char tmpl[] = "/tmp/asn-bench-XXXXXX";
  if (!mkdtemp(tmpl)) die("cannot create a scratch folder");
  dir_ = tmpl;
  port_ = free_port();
  const std::string bin = ASN_BIN_DIR;
  proc_ = std::make_unique<asn::test::ChildProcess>(
      std::vector<std::string>{bin + "/asnd", "--foreground", "--listen",
                               "127.0.0.1:" + std::to_string(port_), "--asnr", bin + "/asnr",
                               "--log-dir", dir_ + "/logs", "--log", dir_ + "/asnd.log"});
  // asnd prints its address once it listens; connecting is the simpler proof.
  for (int i = 0; i < 500; ++i) {
    std::error_code ec;
    if (appcom::Connection::connect("127.0.0.1", port_, std::chrono::seconds(1), ec)) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  die("asnd did not start listening (see " + dir_ + "/asnd.log)");
}

Asnd::~Asnd() {
  // Registries outlive asnd: stop the ones it started for us, then asnd.
  for (pid_t pid : registries_) {
    kill(pid, SIGTERM);
    for (int i = 0; i < 500 && kill(pid, 0) == 0; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  proc_.reset();
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

std::string Asnd::ask(const std::string& request) {
  auto c = connect(port_);
  appcom::Frame q, r;
  q.flags = appcom::kString | appcom::kReplyExpected;
  q.payload = request;
  if (auto ec = c->request(q, r, std::chrono::seconds(30))) die(c->describe(ec));
  if (r.has(appcom::kError)) die(request + ": " + r.payload);
  return r.payload;
}

std::uint16_t Asnd::locate(const std::string& name) {
  std::istringstream in(ask("ASND-registry-info " + name));
  std::string host;
  int port = 0;
  in >> host >> port;
  if (port <= 0) die("bad registry-info answer for " + name);
  pid_t pid = pid_of(name);
  if (std::find(registries_.begin(), registries_.end(), pid) == registries_.end())
    registries_.push_back(pid);
  return static_cast<std::uint16_t>(port);
}

pid_t Asnd::pid_of(const std::string& name) {
  // One {NAME HOST PORT PID} element per registry; names are plain words.
  std::string list = ask("ASND-list");
  std::replace(list.begin(), list.end(), '{', ' ');
  std::replace(list.begin(), list.end(), '}', ' ');
  std::istringstream in(list);
  std::string n, host;
  int port = 0;
  long pid = 0;
  while (in >> n >> host >> port >> pid)
    if (n == name) return static_cast<pid_t>(pid);
  die("registry " + name + " is not in ASND-list");
}

long rss_kib(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

}  // namespace asn::bench
