// `tillsim sieve-fit` and `tillsim sampler-bias` end to end on the thesis' own data (seed 002):
// exit codes, JSON keys, the numbers of Tables 3-1-5 and 3-3-9, error messages.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"

namespace {

using namespace tillsim_test;
using nlohmann::json;

std::string soil(const std::string& f) { return scenario_path("soil/" + f); }

TEST(SieveFitCli, WorkedExampleReproducesTable315) {
  const auto r = tillsim("sieve-fit " + soil("table_3_1_4.csv") + " --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = json::parse(r.out);
  for (const char* k : {"log_normal", "rosin_rammler", "gaudin_schuhmann", "weibull_m0_5", "weibull_m1", "weibull_m2"})
    ASSERT_TRUE(j["models"].contains(k)) << k;
  for (const char* k : {"weibull_m0_5", "weibull_m1", "weibull_m2"})
    for (const char* p : {"r", "a", "b", "mean_mm", "sd_mm", "x50_mm"}) EXPECT_TRUE(j["models"][k].contains(p)) << k << p;
  const auto& w = j["models"]["weibull_m2"];
  // The independent recomputation (docs/validation.md §9): r 0.9994, a 0.02173, b 0.06619, mean 37.7,
  // SD 21.3, x50 35.3.
  EXPECT_NEAR(w["r"].get<double>(), 0.9994, 5e-5);
  EXPECT_NEAR(w["a"].get<double>(), 0.02173, 5e-6);
  EXPECT_NEAR(w["b"].get<double>(), 0.06619, 5e-6);
  EXPECT_NEAR(w["mean_mm"].get<double>(), 37.7, 0.05);
  EXPECT_NEAR(w["sd_mm"].get<double>(), 21.3, 0.05);
  EXPECT_NEAR(w["x50_mm"].get<double>(), 35.3, 0.05);
  // RR r 0.998, n 1.490; GS r 0.9989, m 1.327 (the same recomputation).
  EXPECT_NEAR(j["models"]["rosin_rammler"]["r"].get<double>(), 0.998, 5e-4);
  EXPECT_NEAR(j["models"]["rosin_rammler"]["n"].get<double>(), 1.490, 5e-4);
  EXPECT_TRUE(j["models"]["rosin_rammler"].contains("d_mm"));
  EXPECT_NEAR(j["models"]["gaudin_schuhmann"]["r"].get<double>(), 0.9989, 5e-5);
  EXPECT_NEAR(j["models"]["gaudin_schuhmann"]["m"].get<double>(), 1.327, 5e-4);
  EXPECT_TRUE(j["models"]["gaudin_schuhmann"].contains("k_mm"));
  EXPECT_EQ(j["best"], "weibull_m2");
  // Same inputs, same bytes.
  EXPECT_EQ(tillsim("sieve-fit " + soil("table_3_1_4.csv") + " --json").out, r.out);
}

TEST(SieveFitCli, TextOutputNamesTheBestLaw) {
  const auto r = tillsim("sieve-fit " + soil("table_3_1_4.csv"));
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("best law by r: Weibull m = 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.9994"), std::string::npos) << r.out;
}

TEST(SieveFitCli, SieveRemovalCasesNeedTheOrigin) {
  // Table 3-3-9, base and −2,−8,−63 mm: a 0.0237 / 0.0294, b 0.0861 / 0.0369 (printed, ±1e-4).
  for (const auto& [f, a, b] : {std::tuple{"table_3_3_8_base.csv", 0.0237, 0.0861}, std::tuple{"table_3_3_8_no2_8_63.csv", 0.0294, 0.0369}}) {
    const auto r = tillsim("sieve-fit --include-origin --json " + soil(f));
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto w = json::parse(r.out)["models"]["weibull_m2"];
    EXPECT_NEAR(w["a"].get<double>(), a, 1e-4) << f;
    EXPECT_NEAR(w["b"].get<double>(), b, 1e-4) << f;
    const auto without = json::parse(tillsim("sieve-fit --json " + soil(f)).out)["models"]["weibull_m2"];
    EXPECT_GT(std::abs(without["b"].get<double>() - b), 0.01) << f;
  }
}

TEST(SieveFitCli, BadDataExitsThreeWithPositions) {
  const fs::path bad = scratch() / "bad_sieves.csv";
  std::ofstream(bad) << "opening_mm,retained_g\n0,1\n4,-2\n2,3\n";
  const auto r = tillsim("sieve-fit " + bad.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find(bad.string() + ":3:3: retained_g: must be a finite number ≥ 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(bad.string() + ":4:1: opening_mm: openings must increase"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(tillsim("sieve-fit " + (scratch() / "missing.csv").string()).rc, 3);
  EXPECT_EQ(tillsim("sieve-fit").rc, 2);
}

TEST(SieveFitCli, AQuotedCrlfFileReadsAsThePlainOne) {
  // Reproduced: `"opening_mm","retained_g"` (Excel, pandas QUOTE_ALL) was refused on every line. The
  // worked example with every field quoted and CRLF line ends must print the plain file's JSON.
  const fs::path q = scratch() / "quoted_sieves.csv";
  {
    std::ofstream out(q, std::ios::binary);
    out << "\xEF\xBB\xBF\"opening_mm\",\"retained_g\"\r\n";
    const auto plain = json::parse(tillsim("sieve-fit --json " + soil("table_3_1_4.csv")).out);
    for (const auto& row : plain["sieves"]) out << '"' << row["opening_mm"].dump() << "\",\"" << row["retained_g"].dump() << "\"\r\n";
  }
  const auto r = tillsim("sieve-fit --json " + q.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  auto got = json::parse(r.out), want = json::parse(tillsim("sieve-fit --json " + soil("table_3_1_4.csv")).out);
  got.erase("file"), want.erase("file");
  EXPECT_EQ(got, want);
}

TEST(SieveFitCli, NoNonFiniteNumberIsEverPrinted) {
  // Reproduced: openings 0, 1e-308, 2e-308, 1e308 exited 0 printing "sigma_g inf", "-nan" and
  // "gamma_mm -inf" (null in JSON). Now exit 3, each bad opening at its row, nothing on stdout.
  const fs::path bad = scratch() / "tiny_openings.csv";
  std::ofstream(bad) << "opening_mm,retained_g\n0,1\n1e-308,1\n2e-308,1\n1e308,1\n";
  for (const char* json : {"", " --json"}) {
    const auto r = tillsim("sieve-fit " + bad.string() + json);
    EXPECT_EQ(r.rc, 3);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(bad.string() + ":3:1: opening_mm: a sieve opening must be from 0.001 to 10000 mm"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(bad.string() + ":5:1: "), std::string::npos) << r.err;
  }
}

TEST(SieveFitCli, APathThatIsNotUtf8IsAUsageErrorWithJson) {
  // Reproduced: a file named "caf\xE9.csv" (Latin-1) made the JSON writer throw: "error:
  // [json.exception.type_error.316] ...", exit 1. The path is an argument: exit 2 naming FILE. Text
  // output prints the path as it is.
  const fs::path latin1 = scratch() / "caf\xE9.csv";
  fs::copy_file(soil("table_3_1_4.csv"), latin1, fs::copy_options::overwrite_existing);
  const auto r = tillsim("sieve-fit --json '" + latin1.string() + "'");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "tillsim sieve-fit: FILE: byte 0xE9 of the path is not UTF-8, which --json cannot print\n");
  EXPECT_EQ(tillsim("sieve-fit '" + latin1.string() + "'").rc, 0);
}

TEST(SieveFitCli, AHeaderWithoutRowsIsAnErrorAtTheHeader) {
  const fs::path empty = scratch() / "header_only.csv";
  std::ofstream(empty) << "opening_mm,retained_g\n";
  const auto r = tillsim("sieve-fit " + empty.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_EQ(r.err, empty.string() + ":1:1: no data rows after the header\n");
}

}  // namespace

namespace {
using namespace tillsim_test;
using nlohmann::json;

TEST(SamplerBiasCli, JsonReportsBothCutsAndTheirSum) {
  const auto r = tillsim("sampler-bias --clod-mm 8 --sampler-mm 100 --separator-mm 50 --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = json::parse(r.out);
  // Table 3-2-5 lattice SPL 50 PD 8: 3-axis 1.71 %; Table 3-2-3 SD 100 PD 8: 1.69 % (±0.02,
  // docs/validation.md §9).
  EXPECT_NEAR(j["separator"]["three_axis"]["effect_pct"].get<double>(), 1.71, 0.01);
  EXPECT_NEAR(j["sampler"]["three_axis"]["effect_pct"].get<double>(), 1.69, 0.02);
  EXPECT_NEAR(j["both_sum"]["three_axis"]["effect_pct"].get<double>(),
              j["separator"]["three_axis"]["effect_pct"].get<double>() + j["sampler"]["three_axis"]["effect_pct"].get<double>(), 1e-9);
  EXPECT_NE(j["both_note"].get<std::string>().find("sum"), std::string::npos);
  for (const char* k : {"three_axis", "equal_volume", "sieve"})
    for (const char* f : {"mean_mm", "sd_mm", "effect_pct"}) EXPECT_TRUE(j["sampler"][k].contains(f)) << k << f;
}

TEST(SamplerBiasCli, UsageErrorsExitTwo) {
  EXPECT_EQ(tillsim("sampler-bias --clod-mm 64 --separator-mm 50").rc, 2);  // PD ≥ SPL
  EXPECT_EQ(tillsim("sampler-bias --arrangement hexagonal").rc, 2);
  EXPECT_EQ(tillsim("sampler-bias --sampler-only --separator-only").rc, 2);
  // SD/PD = 10000 once ran for minutes in gigabytes; the limit is SD/PD ≤ 1000 (docs/cli.md).
  const auto big = tillsim("sampler-bias --clod-mm 0.05 --sampler-mm 500 --sampler-only");
  EXPECT_EQ(big.rc, 2);
  EXPECT_NE(big.err.find("--sampler-mm"), std::string::npos) << big.err;
  EXPECT_NE(big.err.find("1000"), std::string::npos) << big.err;
  // The separator alone does not meet the sampler's limit (SPL/PD = 10000 is cheap: one column of clods).
  EXPECT_EQ(tillsim("sampler-bias --clod-mm 0.05 --separator-mm 500 --separator-only").rc, 0);
}
}  // namespace
