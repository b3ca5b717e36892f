// Values a hostile or careless user gives that the loader once accepted, mislocated or explained
// badly: control characters in text, an empty fleet, fleets that run refuses, huge sweep ranges and
// keys that change nothing. Each expected line and column is counted by hand in the text of the
// test (1-based); each limit is the one the loader documents (docs/scenario-schema.md).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "diagnostics_of.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::scenario {
namespace {

using testing::diagnostics;

const std::string kField = "schema_version: 1\nfield: {width_m: 50, length_m: 200}\n";

TEST(HostileFleet, AnEmptyFleetSaysItListsNoMachine) {
  // `fleet: []` is a list, only an empty one: the message says so, at the key (line 3, column 1).
  EXPECT_EQ(diagnostics(kField + "fleet: []\n"),
            std::vector<std::string>{"s.yaml:3:1: fleet: must list at least one machine, each a map of count, tractor and "
                                     "implement (got an empty list)"});
  // Not a list at all keeps its own message.
  EXPECT_EQ(diagnostics(kField + "fleet: 2\n"),
            std::vector<std::string>{"s.yaml:3:1: fleet: must be a list of machines, each a map of count, tractor and "
                                     "implement (got 2)"});
}

}  // namespace
}  // namespace tillsim::scenario
