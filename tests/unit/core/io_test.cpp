#include "tillsim/core/io.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace tillsim::core
