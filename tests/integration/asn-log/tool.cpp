// posix_spawn with captured output; traces from asnr --script or the replay.
#include "tool.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "replay.hpp"

extern char** environ;

namespace asnlog_test {

Scratch::Scratch() {
  std::string tmpl = "/tmp/asn-log-test." + std::string(6, 'X');  // mkdtemp's template
  REQUIRE(mkdtemp(tmpl.data()) != nullptr);
  path = tmpl;
}

Scratch::~Scratch() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  REQUIRE(out.good());
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

Outcome run(const std::string& program, const std::vector<std::string>& args, const std::string& stdout_to) {
  Scratch io;
  std::string bin = std::string(ASN_BIN_DIR) + "/" + program;
  std::vector<char*> argv{const_cast<char*>(bin.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::string out = io.file("out"), err = io.file("err");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, stdout_to.empty() ? out.c_str() : stdout_to.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  pid_t pid = 0;
  int rc = posix_spawn(&pid, bin.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  REQUIRE(rc == 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  return {WEXITSTATUS(status), stdout_to.empty() ? read_file(out) : std::string(), read_file(err)};
}

std::string make_trace(const std::string& name, const Scratch& dir) {
  std::string path = dir.file(name + ".jsonl");
#ifdef ASN_HAVE_ASNR
  std::string script = dir.file(name + ".asnr");
  write_file(script, thesis_script(name));
  Outcome r = run("asnr", {"--script", script, "--name", name, "--log-dir", dir.path});
  INFO(r.err);
  REQUIRE(r.status == 0);
#else
  REQUIRE(replay(name, path) == "");
#endif
  REQUIRE(std::filesystem::exists(path));
  return path;
}

}  // namespace asnlog_test
