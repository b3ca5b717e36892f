// `tillsim report`: one self-contained HTML page per scenario, its numbers those `tillsim run`
// prints for the same scenario (the expected values are the run's own, parsed from its output).
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "cli_helpers.hpp"

namespace {

using namespace tillsim_test;

/// Each method's total as `tillsim run` prints it: "  mixed   15809.77 s  (...)" under best, else
/// "method back: total 16185.11 s".
std::map<std::string, std::string> run_totals(const std::string& out) {
  std::map<std::string, std::string> totals;
  const std::regex best_line(R"(\n  ([a-z_]+) +([0-9]+\.[0-9]{2}) s  \()");
  for (std::sregex_iterator it(out.begin(), out.end(), best_line), end; it != end; ++it) totals[(*it)[1]] = (*it)[2];
  if (totals.empty()) {
    std::smatch m;
    if (std::regex_search(out, m, std::regex(R"(method ([a-z_]+): total ([0-9]+\.[0-9]{2}) s)"))) totals[m[1]] = m[2];
  }
  return totals;
}

/// Each method's total in the page's method table.
std::map<std::string, std::string> page_totals(const std::string& html) {
  std::map<std::string, std::string> totals;
  const std::regex row(R"re(<tr data-method="([a-z_]+)"[^>]*><td>[^<]*</td><td class="num total">([0-9]+\.[0-9]{2})</td>)re");
  for (std::sregex_iterator it(html.begin(), html.end(), row), end; it != end; ++it) totals[(*it)[1]] = (*it)[2];
  return totals;
}

struct Page {
  std::string html;
  std::string run_out;
};

Page report_and_run(const std::string& scenario, const std::string& name) {
  const fs::path out = scratch() / (name + ".html");
  const auto rep = tillsim("report " + scenario + " --out " + out.string() + " -j 2");
  EXPECT_EQ(rep.rc, 0) << rep.err;
  const auto run = tillsim("run " + scenario + " -j 2");
  EXPECT_EQ(run.rc, 0) << run.err;
  EXPECT_NE(rep.out.find("wrote " + out.string()), std::string::npos) << rep.out;
  return {slurp(out), run.out};
}

/// What every page holds: HTML5 with its charset, the inline map and charts, nothing fetched.
void expect_self_contained(const std::string& html) {
  EXPECT_EQ(html.rfind("<!DOCTYPE html>\n", 0), 0u);
  EXPECT_NE(html.find("<meta charset=\"utf-8\">"), std::string::npos);
  EXPECT_NE(html.find("<div class=\"figure map\">\n<svg"), std::string::npos);
  EXPECT_NE(html.find("<g class=\"op\""), std::string::npos);  // the map's operations
  EXPECT_NE(html.find("<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"bars\""), std::string::npos);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  EXPECT_FALSE(std::regex_search(html, std::regex(R"re((src|href)\s*=\s*["']?\s*(https?:)?//)re", std::regex::icase)));
  EXPECT_FALSE(std::regex_search(html, std::regex(R"(url\(\s*["']?https?:)", std::regex::icase)));
  EXPECT_NE(html.find("</html>\n"), std::string::npos);
  // Every id once: the map's ids (its group "map", the clip paths its inset and plot refer to) are
  // the page's too, and a second of a name would capture the reference.
  std::map<std::string, int> ids;
  const std::regex id(R"re(\sid="([^"]*)")re");
  for (std::sregex_iterator it(html.begin(), html.end(), id), end; it != end; ++it) EXPECT_EQ(++ids[(*it)[1]], 1) << (*it)[1];
  EXPECT_EQ(ids.count("map"), 1u);
}

TEST(CliReport, PaperDefaultHasEveryMethodAsRunPrintsIt) {
  const Page p = report_and_run(scenario_path("paper/default.yaml"), "default");
  expect_self_contained(p.html);
  const auto run = run_totals(p.run_out);
  ASSERT_EQ(run.size(), 4u) << p.run_out;
  EXPECT_EQ(page_totals(p.html), run);
  // The closed forms beside the chosen method, as run prints them.
  EXPECT_NE(p.run_out.find("published 15204.48 s (+1.90 %), exact 15408.46 s (+0.55 %)"), std::string::npos);
  EXPECT_NE(p.html.find("<td class=\"num\">15204.48</td><td class=\"num\">+1.90</td><td class=\"num\">15408.46</td>"
                        "<td class=\"num\">+0.55</td>"),
            std::string::npos);
  EXPECT_NE(p.html.find("<tr data-method=\"semi_continuous\" class=\"chosen\">"), std::string::npos);
  EXPECT_NE(p.html.find("<table class=\"clearance\">"), std::string::npos);
  EXPECT_NE(p.html.find("<td>name</td><td>paper default, 1 ha, L/W 4</td>"), std::string::npos);
}

TEST(CliReport, SameScenarioGivesTheSameBytes) {
  const fs::path a = scratch() / "a.html", b = scratch() / "b.html";
  const std::string s = scenario_path("paper/default.yaml");
  ASSERT_EQ(tillsim("report " + s + " --set field.length_m=120 --out " + a.string() + " -j 1").rc, 0);
  ASSERT_EQ(tillsim("report " + s + " --set field.length_m=120 --out " + b.string() + " -j 2").rc, 0);
  EXPECT_EQ(slurp(a), slurp(b));
  EXPECT_NE(slurp(a).find("<td>field.length_m</td><td>120</td>"), std::string::npos);
}

TEST(CliReport, FleetShowsEachMachine) {
  const Page p = report_and_run(scenario_path("examples/fleet.yaml"), "fleet");
  expect_self_contained(p.html);
  EXPECT_EQ(page_totals(p.html), run_totals(p.run_out));
  EXPECT_EQ(page_totals(p.html).size(), 4u);
  EXPECT_NE(p.html.find("<section id=\"report-fleet\">"), std::string::npos);
  // Makespan and machine 2's busy time as run prints them ("busy 15547.02 s").
  EXPECT_NE(p.html.find("makespan 15547.02 s"), std::string::npos);
  EXPECT_NE(p.run_out.find("busy 15547.02 s"), std::string::npos);
  EXPECT_NE(p.html.find("<td>second tractor</td>"), std::string::npos);
}

TEST(CliReport, StochasticShowsTheReplicationsSpread) {
  const Page p = report_and_run(scenario_path("examples/stochastic.yaml"), "stochastic");
  expect_self_contained(p.html);
  EXPECT_EQ(page_totals(p.html), run_totals(p.run_out));
  EXPECT_NE(p.html.find("<table class=\"replications\">"), std::string::npos);
  // The chosen method's spread as run prints it: "total mean 15493.02 s (sd 0.51 s, ...) 5 % 15492.19 s".
  EXPECT_NE(p.run_out.find("total mean 15493.02 s (sd 0.51 s"), std::string::npos);
  EXPECT_NE(p.html.find("<td class=\"num\">15493.02</td><td class=\"num\">0.51</td><td class=\"num\">15492.19</td>"), std::string::npos);
  EXPECT_NE(p.html.find("<th>p fastest (%)</th>"), std::string::npos);
  EXPECT_NE(p.html.find("<td class=\"num\">100.0</td>"), std::string::npos);  // semi_continuous, as run's 100.0 %
}

TEST(CliReport, PolygonShowsItsShape) {
  const Page p = report_and_run(scenario_path("examples/trapezoid.yaml"), "trapezoid");
  expect_self_contained(p.html);
  EXPECT_EQ(page_totals(p.html), run_totals(p.run_out));
  EXPECT_EQ(page_totals(p.html).size(), 4u);
  EXPECT_NE(p.html.find("<section id=\"report-shape\">"), std::string::npos);
  // As run prints it: "field of 4 edges, 66.6667 m across × 200 m along the passes (1.000 ha)".
  EXPECT_NE(p.run_out.find("field of 4 edges, 66.6667 m across × 200 m along the passes (1.000 ha)"), std::string::npos);
  EXPECT_NE(p.html.find("<td>edges</td><td class=\"num\">4</td>"), std::string::npos);
  EXPECT_NE(p.html.find("<td>across the passes (m)</td><td class=\"num\">66.6667</td>"), std::string::npos);
  EXPECT_NE(p.html.find("<td>area (ha)</td><td class=\"num\">1.000</td>"), std::string::npos);
  EXPECT_NE(p.html.find("none (the paper's formulas are of rectangular fields)"), std::string::npos);
}

TEST(CliReport, BadScenarioFailsAsRunDoesAndWritesNothing) {
  const fs::path bad = scratch() / "bad.yaml";
  std::ofstream(bad) << "field:\n  width_m: -5\n";
  const fs::path out = scratch() / "bad.html";
  const auto rep = tillsim("report " + bad.string() + " --out " + out.string());
  const auto run = tillsim("run " + bad.string());
  EXPECT_EQ(rep.rc, 3) << rep.err;
  EXPECT_EQ(rep.rc, run.rc);
  EXPECT_EQ(rep.err, run.err);
  EXPECT_NE(rep.err.find(bad.string() + ":2:3: field.width_m: "), std::string::npos) << rep.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliReport, UsageErrors) {
  const std::string s = scenario_path("paper/default.yaml");
  EXPECT_EQ(tillsim("report " + s).rc, 2);  // --out is required
  // A scenario file named as a page would be (.html), so that --out on it passes the extension rule.
  const fs::path copy = scratch() / "copy.html";
  fs::copy_file(s, copy, fs::copy_options::overwrite_existing);
  const auto over = tillsim("report " + copy.string() + " --out " + copy.string());
  EXPECT_EQ(over.rc, 2);
  EXPECT_EQ(over.err, "tillsim report: --out " + copy.string() + ": would overwrite the scenario file " + copy.string() + "\n");
  EXPECT_EQ(slurp(copy), slurp(s));
}

TEST(CliReport, ClearanceErrorWritesThePageAndExitsAsRun) {
  // One method, so that run does not search for the headlands each would need (seconds).
  const std::string s = scenario_path("paper/default.yaml") + " --set clearance.mode=error --set plan.peripheral=semi_continuous";
  const fs::path out = scratch() / "error.html";
  const auto rep = tillsim("report " + s + " --out " + out.string());
  EXPECT_EQ(rep.rc, 4);
  EXPECT_EQ(rep.rc, tillsim("run " + s).rc);
  EXPECT_NE(slurp(out).find("<!DOCTYPE html>"), std::string::npos);
}

}  // namespace
