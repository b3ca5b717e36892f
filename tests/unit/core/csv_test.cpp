#include "tillsim/core/csv.hpp"

#include <gtest/gtest.h>

namespace tillsim::core {
namespace {

TEST(Csv, ALeadingUtf8BomIsDropped) {
  // Excel's "CSV UTF-8" starts the file with EF BB BF; the header after it must still match, and the
  // fields' columns count from after it (hand count: "1" at column 1, "2" at column 3 of line 2).
  std::vector<Diagnostic> errors;
  const auto rows = read_csv("\xEF\xBB\xBF" "a,b\n1,2\n", "a,b", 2, "f.csv", errors);
  EXPECT_TRUE(errors.empty());
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].line, 2);
  EXPECT_EQ(rows[0].fields[0].text, "1");
  EXPECT_EQ(rows[0].fields[1].col, 3);
}

TEST(Csv, ABomAnywhereElseIsNotDropped) {
  // Only a leading mark is a BOM: a header with the mark in its middle is still a wrong header.
  std::vector<Diagnostic> errors;
  (void)read_csv("a\xEF\xBB\xBF,b\n1,2\n", "a,b", 2, "f.csv", errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].str(), "f.csv:1:1: header must be 'a,b'");
}

}  // namespace
}  // namespace tillsim::core
