// Harness: soil-movement EC data as `tillsim soil-movement` reads them, each case analysed with and
// without the EC-sum correction, then their mean. A case the methods cannot analyse is an input
// error there (std::invalid_argument turned into FILE:LINE), so it is here.
#include <stdexcept>
#include <vector>

#include "fuzz_support.hpp"
#include "tillsim/soil/movement.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tillsim;
  if (size > fuzz::kMaxInputBytes) return 0;
  fuzz::expect_documented_errors([&] {
    const std::vector<soil::Case> cases = soil::parse_movement_csv(fuzz::text_of(data, size), "fuzz.csv");
    for (const bool correct : {true, false}) {
      std::vector<soil::CaseResult> results;
      for (const auto& c : cases) {
        fuzz::require(!c.plots.empty(), "a case without plots");
        try {
          results.push_back(soil::analyse(c, correct));
        } catch (const std::invalid_argument&) {
          results.clear();
          break;
        }
      }
      if (!results.empty()) (void)soil::mean(results);
    }
  });
  return 0;
}
