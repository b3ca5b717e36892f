#pragma once
// Running the tillsim binary from tests: a scratch folder per test process, stdout, stderr and the
// exit code of one command.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace tillsim_test {

namespace fs = std::filesystem;

struct Result {
  int rc = -1;
  std::string out, err;
};


inline fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("tillsim_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Each test process removes its scratch folder when it ends.
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(scratch(), ignored);
  }
};
inline ::testing::Environment* const kCleanup = ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

/// Runs a shell command, capturing stdout and the exit code.
inline Result shell(const std::string& cmd) {
  Result r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// Runs tillsim with `args` (shell words), capturing stdout, stderr and the exit code.
inline Result tillsim(const std::string& args) {
  const fs::path err = scratch() / "stderr.txt";
  Result r = shell(std::string(TILLSIM_EXE) + " " + args + " 2>" + err.string());
  r.err = slurp(err);
  return r;
}

inline std::string scenario_path(const std::string& rel) { return std::string(TILLSIM_SOURCE_DIR) + "/scenarios/" + rel; }

}  // namespace tillsim_test
