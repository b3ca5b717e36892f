#include "tillsim/core/io.hpp"

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tillsim/core/diagnostic.hpp"

namespace tillsim::core {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(WriteFileAtomically, ReplacesTheWholeFileAndLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / ("tillsim_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(dir);
  const fs::path f = dir / "out.csv";
  write_file_atomically(f, "old\n");
  write_file_atomically(f, "new content\n");
  EXPECT_EQ(slurp(f), "new content\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  fs::remove_all(dir);
}

TEST(WriteFileAtomically, ThrowsNamingThePathWhenTheDirectoryIsMissing) {
  const fs::path f = fs::temp_directory_path() / "tillsim_no_such_dir" / "x.csv";
  try {
    write_file_atomically(f, "x");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos);
  }
}


/// A directory of the test's own, removed after it.
class InputRule : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tillsim_input_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path file(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  /// What read_input_file says of `p`: its one message, or "read: CONTENT".
  static std::string read_says(const fs::path& p, std::size_t max_bytes = kMaxInputBytes) {
    try {
      return "read: " + read_input_file(p, max_bytes);
    } catch (const InputError& e) {
      return e.what();
    }
  }
  fs::path dir_;
};

TEST_F(InputRule, ARegularFileAndASymlinkToOneAreRead) {
  const fs::path f = file("a.yaml", "schema_version: 1\n");
  fs::create_symlink(f, dir_ / "link.yaml");
  EXPECT_EQ(input_file_problem(f), std::nullopt);
  EXPECT_EQ(read_says(dir_ / "link.yaml"), "read: schema_version: 1\n");
}

TEST_F(InputRule, WhatIsNoRegularFileIsRefusedWithTheReasonAndNeverBlocks) {
  // A FIFO with no writer: opening it for reading without O_NONBLOCK would wait for one for ever.
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  fs::create_symlink(dir_ / "loop_a", dir_ / "loop_b");
  fs::create_symlink(dir_ / "loop_b", dir_ / "loop_a");
  fs::create_symlink("/dev/null", dir_ / "null_link");
  fs::create_directories(dir_ / "folder");
  // A listening Unix socket: a file of the directory that open(2) cannot read.
  const int sock = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  const std::string sock_path = (dir_ / "sock").string();
  ASSERT_LT(sock_path.size(), sizeof addr.sun_path);
  std::memcpy(addr.sun_path, sock_path.c_str(), sock_path.size() + 1);
  ASSERT_EQ(::bind(sock, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
  // The words of strerror(3) and of the rule (io.hpp).
  const std::vector<std::pair<fs::path, std::string>> cases{
      {dir_ / "missing.yaml", "No such file or directory"},
      {dir_ / "fifo", "is a FIFO (named pipe), not a regular file"},
      {dir_ / "loop_a", "Too many levels of symbolic links"},
      {dir_ / "null_link", "is a character device, not a regular file"},
      {"/dev/zero", "is a character device, not a regular file"},
      {dir_ / "folder", "is a directory, not a file"},
      {dir_ / "sock", "is a socket, not a regular file"},
  };
  for (const auto& [path, why] : cases) {
    EXPECT_EQ(input_file_problem(path), why) << path;
    EXPECT_EQ(read_says(path), path.string() + ": cannot open: " + why);
  }
  ::close(sock);
}

TEST_F(InputRule, AFileOverTheLimitIsRefusedByItsSize) {
  const fs::path f = file("big.csv", std::string(1001, 'x'));
  EXPECT_EQ(read_says(f, 1000), f.string() + ": larger than 1000 bytes, the limit for this kind of input file: refused");
  EXPECT_EQ(read_says(f, 1001), "read: " + std::string(1001, 'x'));
  EXPECT_EQ(InputFile(f).size_bytes(), 1001u);
}

}  // namespace
}  // namespace tillsim::core
