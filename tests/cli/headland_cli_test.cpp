// `tillsim headland SCENARIO`: the search upward to the first width that fits (every width with
// --all), the scenario's own headland not read, and what cannot fit, or would take too long to
// search, refused before any width is simulated.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"

namespace {

using namespace tillsim_test;

const std::string kDefault = scenario_path("paper/default.yaml");

TEST(CliHeadland, SimulatesUpwardToTheFirstWidthThatFitsAndEveryWidthWithAll) {
  // The paper's field and machine: the semi-continuous plan fits from 9.26 m (docs/cli.md), the
  // 610th width from the 3.17 m bound ((9.26 − 3.17)/0.01 + 1, hand), of the 2149 to 24.65 m.
  const auto r = tillsim("headland " + kDefault + " --method semi_continuous --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& m = j["methods"]["semi_continuous"];
  EXPECT_EQ(m["min_headland_m"], 9.26);
  EXPECT_EQ(m["widths_simulated"], 610);
  EXPECT_TRUE(m["fails_again_at_m"].is_null());  // the wider widths were not searched
  EXPECT_EQ(j["searched"]["widths"], 2149);
  EXPECT_EQ(j["searched"]["all"], false);
  // The work done, within the bound.
  EXPECT_GT(j["searched"]["work_operations"].get<double>(), 0.0);
  EXPECT_LE(j["searched"]["work_operations"].get<double>(), j["searched"]["work_bound_operations"].get<double>());
  EXPECT_TRUE(m["bounded"].is_null());
  const auto all = tillsim("headland " + kDefault + " --method semi_continuous --json --all");
  ASSERT_EQ(all.rc, 0) << all.err;
  const auto k = nlohmann::json::parse(all.out);
  EXPECT_EQ(k["methods"]["semi_continuous"]["min_headland_m"], 9.26);
  EXPECT_EQ(k["methods"]["semi_continuous"]["widths_simulated"], 2149);
  EXPECT_TRUE(k["methods"]["semi_continuous"]["fails_again_at_m"].is_array());
  // The text states the work done and its bound before the answers.
  const auto text = tillsim("headland " + kDefault + " --method semi_continuous");
  EXPECT_NE(text.out.find("widths 3.17 to 24.65 m, 2149 per method, simulated upward to the first that fits; "), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find(" operations' work done, of the 4e+08 a search may do):"), std::string::npos) << text.out;
}

TEST(CliHeadland, TheScenariosOwnHeadlandIsNotRead) {
  // A 1000 m headland could not be the paper field's; the search chooses its own.
  const auto r = tillsim("headland " + kDefault + " --method semi_continuous --set field.headland_m=1000 --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["methods"]["semi_continuous"]["min_headland_m"], 9.26);
}

TEST(CliHeadland, AnImplementNoHeadlandCanHoldIsRefusedAtOnceAtItsKey) {
  // scenarios/examples/l_shaped.yaml with a 50 m implement: its narrower side, 100 m, leaves
  // headlands of at most (100 − 50)/2 = 25 m, narrower than the implement (hand).
  const std::string l_shaped = scenario_path("examples/l_shaped.yaml");
  const auto set = tillsim("headland " + l_shaped + " --set implement.width_m=50");
  EXPECT_EQ(set.rc, 2) << set.err;
  EXPECT_NE(set.err.find("--set implement.width_m=50: is 50 m, and a headland must be at least as wide as the implement: the field's "
                         "narrower side, 100 m, leaves headlands of at most (100 − 50)/2 = 25.00 m"),
            std::string::npos)
      << set.err;
  // The same written in the file: its line and column.
  const fs::path copy = scratch() / "l_50.yaml";
  std::ifstream in(l_shaped);
  std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  yaml.replace(yaml.find("width_m: 0.7"), 12, "width_m: 50");
  std::ofstream(copy) << yaml;
  const auto file = tillsim("headland " + copy.string());
  EXPECT_EQ(file.rc, 3) << file.err;
  EXPECT_EQ(file.err.rfind(copy.string() + ":11:36: implement.width_m: is 50 m, and a headland must be at least as wide", 0), 0u)
      << file.err;
}

TEST(CliHeadland, ABigRectangleIsSearchedTheWorkCountedAsDone) {
  // A 2 km square: 99 649 widths (hand), each plan up to 28 596 operations; a search that counted
  // every width's whole plan would refuse it, but the plans that leave stop at their first leaving
  // operation, and the answer comes at once.
  const auto r = tillsim("headland " + kDefault + " --set field.width_m=2000 --set field.length_m=2000 --method semi_continuous --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["searched"]["widths"], 99649);
  EXPECT_TRUE(j["methods"]["semi_continuous"]["min_headland_m"].is_number());
  EXPECT_LE(j["searched"]["work_operations"].get<double>(), 4e8);
}

}  // namespace
