#include "tillsim/core/diagnostic.hpp"

#include <gtest/gtest.h>

namespace tillsim::core {
namespace {

TEST(Diagnostic, PrintsGccStylePositions) {
  EXPECT_EQ((Diagnostic{"a.yaml", 3, 7, "field.width_m: must be > 0"}).str(), "a.yaml:3:7: field.width_m: must be > 0");
  EXPECT_EQ((Diagnostic{"a.yaml", 0, 0, "cannot open"}).str(), "a.yaml: cannot open");
}

TEST(InputError, KeepsEveryDiagnosticInOrder) {
  const InputError e({{"f", 1, 1, "one"}, {"f", 2, 5, "two"}});
  ASSERT_EQ(e.diagnostics().size(), 2u);
  EXPECT_STREQ(e.what(), "f:1:1: one\nf:2:5: two");
}

}  // namespace
}  // namespace tillsim::core
