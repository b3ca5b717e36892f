// The public facade as an outside program uses it: load, run, read; every problem of a bad file
// with its position and key. Expected totals are the README's (the paper's default field).
#include "tillsim/tillsim.hpp"

#include <string>

#include <gtest/gtest.h>

namespace {

const std::string kSource = TILLSIM_SOURCE_DIR;

TEST(Facade, LoadRunAndReadThePapersField) {
  const tillsim::Scenario s = tillsim::load_scenario(kSource + "/scenarios/paper/default.yaml");
  tillsim::World world(s);
  world.run();
  EXPECT_TRUE(world.done());
  EXPECT_EQ(world.result().method, "semi_continuous");
  EXPECT_NEAR(world.result().total_s, 15493.05, 5e-3);  // the README's total
  EXPECT_NEAR(world.result().breakdown_s.at("work"), 14392.0, 1e-6);
}

TEST(Facade, OverridesAsTheCommandLineGivesThem) {
  const auto s = tillsim::load_scenario(kSource + "/scenarios/paper/semi_continuous.yaml",
                                        {"field.width_m=28", "field.length_m=100"});
  tillsim::World world(s);
  world.run();
  EXPECT_NEAR(world.result().total_s, 4741.96, 5e-3);  // the golden vector of the README
}

TEST(Facade, EveryProblemOfABadFileWithItsKey) {
  try {
    (void)tillsim::load_scenario(kSource + "/tests/data/bad/many_errors.yaml");
    FAIL() << "no InputError";
  } catch (const tillsim::InputError& e) {
    ASSERT_GT(e.problems().size(), 1u);
    bool keyed = false;
    for (const auto& p : e.problems()) {
      EXPECT_GT(p.line, 0);
      EXPECT_NE(std::string(e.what()).find(p.str()), std::string::npos);
      keyed |= !p.key.empty() && p.message.rfind(p.key + ": ", 0) == 0;
    }
    EXPECT_TRUE(keyed);
  }
}

}  // namespace
