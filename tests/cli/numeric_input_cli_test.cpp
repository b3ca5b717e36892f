// The numeric commands against inputs that once made them print inf, nan or absurd numbers, exit 0
// on data they could not use, or start work beyond their limits: calibrate, rotary, table1, turn,
// closed-form (sieve-fit and soil-movement have theirs in the soil CLI tests).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"

namespace {

using namespace tillsim_test;
using nlohmann::json;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

/// Every number of `j` is finite; nulls only under `allowed` keys. Returns the first offender's path.
std::string first_bad_number(const json& j, const std::vector<std::string>& allowed, const std::string& at = "") {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) {
      if (v.is_null() && std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
      if (auto bad = first_bad_number(v, allowed, at + "." + k); !bad.empty()) return bad;
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      if (auto bad = first_bad_number(j[i], allowed, at + "[" + std::to_string(i) + "]"); !bad.empty()) return bad;
  } else if (j.is_null() || (j.is_number_float() && !std::isfinite(j.get<double>()))) {
    return at.empty() ? "." : at;
  }
  return "";
}

// ---- calibrate ----

TEST(CalibrateInput, AHeaderWithoutRowsExitsThreeAtTheHeader) {
  // Reproduced: exit 0 with empty tables, where sieve-fit and soil-movement exit 3 for the same.
  const auto p = write("cal_header_only.csv", "# measured on 1 May\nseries,x_m,y\n");
  const auto r = tillsim("calibrate --data " + p.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, p.string() + ":2:1: no data rows after the header\n");
}

TEST(CalibrateInput, DataThatSupportNoFitExitThreeWithEveryReason) {
  // Reproduced: three u turns all at x = 7 m made the straight-line fit throw past every handler
  // ("tillsim calibrate: error: ...", exit 1). No fit can be made of them: exit 3, at the header.
  const auto p = write("cal_one_x.csv", "series,x_m,y\nu,7,10\nu,7,11\nu,7,12\n");
  const auto r = tillsim("calibrate --data " + p.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(p.string() + ":1:1: no fit can be made: the straight line of u: the parameters cannot all be told "
                                    "apart from these points (lines 2, 3, 4)\n"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(p.string() + ":1:1: no fit can be made: the kinematic fit of omega: no measurements of this series\n"),
            std::string::npos)
      << r.err;
}

TEST(CalibrateInput, ATimeThatDoesNotGrowWithThePathGivesNoSpeed) {
  // Reproduced: constant times (10 s at every interval) fitted a time per metre of about ±1e-15 s/m
  // and printed speeds of -980753727478314.625 and 1030082737715978.5 m/s. The kinematic fits are
  // now skipped with why (the straight lines, slope 0, stay); no speed outside 0.01-50 m/s appears.
  const auto p = write("cal_constant.csv", "series,x_m,y\nu,6,10\nu,7,10\nu,8,10\nomega,1,10\nomega,2,10\nomega,3,10\n");
  const auto r = tillsim("calibrate --json --data " + p.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = json::parse(r.out);
  for (const char* s : {"u", "omega"}) {
    EXPECT_FALSE(j["per_type"].contains(s)) << s;
    EXPECT_NE(j["skipped"][s].get<std::string>().find("is no speed from 0.01 to 50 m/s"), std::string::npos) << j["skipped"][s];
    EXPECT_NEAR(j["straight_lines"][s]["parameters"]["slope"]["value"].get<double>(), 0.0, 1e-12) << s;
  }
  EXPECT_NE(j["skipped"]["u"].get<std::string>().find("(lines 2, 3, 4)"), std::string::npos);
  const auto t = tillsim("calibrate --data " + p.string());
  EXPECT_EQ(t.out.find("980753727478314"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("u        skipped: the fitted time per metre"), std::string::npos) << t.out;
}

TEST(CalibrateInput, ASeriesNameThatIsNotUtf8IsAnErrorAtTheByte) {
  // "om" then Latin-1 é (E9) at line 2, column 3.
  const auto p = write("cal_latin1.csv", "series,x_m,y\nom\xE9ga,1,2\n");
  const auto r = tillsim("calibrate --json --data " + p.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(p.string() + ":2:3: series: byte 0xE9 is not UTF-8"), std::string::npos) << r.err;
}

TEST(CalibrateInput, MoreMeasurementsThanTheLimitAreRefusedBeforeFitting) {
  // The limit is 10000 rows: the 10001st is line 10002.
  std::string text = "series,x_m,y\n";
  for (int i = 0; i < 10001; ++i) text += "u,6," + std::to_string(10 + i % 7) + "\n";
  const auto p = write("cal_many.csv", text);
  const auto r = tillsim("calibrate --data " + p.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_EQ(r.err, p.string() + ":10002:1: more than 10000 data rows: calibrate fits at most this many measurements\n");
}

// ---- rotary ----

TEST(RotaryInput, TheCuspOfAnExactCycloidIsAUsageError) {
  // Reproduced: r = 0.25 m and p = 2πr = 1.5707963267948966 m make a = r (λ = 1); at y = 0 the tip
  // stands still and a_t and the printed θα were -nan. Now exit 2 naming --y-m.
  const std::string cycloid = "rotary --radius-m 0.25 --pitch-m 1.5707963267948966";
  const auto r = tillsim(cycloid + " --y-m 0");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("tillsim rotary: --y-m: at y = 0 m the tip stands still (λ = v/v_r = 1,", 0), 0u) << r.err;
  // Above the bottom every number is finite; θ7 and its approximation (2.19) are null, as there is
  // no bite (r − a = 0 made (2.19) inf, shown as null).
  const auto j = tillsim(cycloid + " --json");
  ASSERT_EQ(j.rc, 0) << j.err;
  const auto out = json::parse(j.out);
  EXPECT_TRUE(out["theta7_approx_deg"].is_null());
  EXPECT_EQ(first_bad_number(out, {"theta7_deg", "theta7_approx_deg", "ridge_height_m", "ridge_area_m2", "bite_area_m2",
                                   "bite_area_approx_m2", "bite_area_as_printed_m2", "untilled_share"}),
            "");
}

TEST(RotaryInput, ADepthOrHeightBeyondTheRotorsDiameterIsAUsageError) {
  // Reproduced: r = 1 cm and h = 1 m reported a 20 cm² bite 100 times deeper than the blade reaches.
  const auto d = tillsim("rotary --radius-m 0.01 --pitch-m 0.002 --depth-m 1");
  EXPECT_EQ(d.rc, 2);
  EXPECT_EQ(d.err,
            "tillsim rotary: --depth-m: must be at most the rotor's diameter 2r = 0.02 m: the blade tip never reaches beyond "
            "it (got 1)\n");
  const auto y = tillsim("rotary --y-m 0.6");
  EXPECT_EQ(y.rc, 2);
  EXPECT_NE(y.err.find("--y-m: must be at most the rotor's diameter 2r = 0.5 m"), std::string::npos) << y.err;
  EXPECT_EQ(tillsim("rotary --y-m 0.5 --depth-m 0.5").rc, 0);  // the top of the rotor is a height
}

TEST(RotaryInput, TheGridHasNoApproximationWithoutABite) {
  // z = 12 blades per plane: a = 12p/2π exceeds r for most of the grid, where (2.19) once gave
  // negative angles beside an empty θ7; both are empty there now.
  const fs::path grid = scratch() / "grid_z12.csv";
  ASSERT_EQ(tillsim("rotary --blades-per-plane 12 --grid " + grid.string()).rc, 0);
  std::ifstream in(grid);
  std::string line;
  std::getline(in, line);  // header: theta7_deg is column 16, theta7_approx_deg 17
  int rows = 0, without_bite = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    for (std::size_t a = 0, b;; a = b + 1) {
      b = line.find(',', a);
      f.push_back(line.substr(a, b == std::string::npos ? std::string::npos : b - a));
      if (b == std::string::npos) break;
    }
    ASSERT_EQ(f.size(), 23u);
    ++rows;
    if (f[15].empty()) ++without_bite;
    EXPECT_EQ(f[15].empty(), f[16].empty()) << line;
  }
  EXPECT_EQ(rows, 2100);
  EXPECT_GT(without_bite, 0);
}

// ---- table1 ----

TEST(Table1Input, AnAreaThatUnderflowsIsAnErrorNotANan) {
  // Reproduced: area 5e-324 m² printed W 0.00, L inf and a formula unit of -nan (and wrote them to
  // the CSV). Now exit 3 at the area (line 3, column 3); no CSV is written.
  const auto p = write("t1_tiny.csv", "l_over_w,area_m2,unit_s_per_1000m2,total_s\n1,1,,\n2,5e-324,,\n");
  const fs::path csv = scratch() / "t1_tiny_out.csv";
  const auto r = tillsim("table1 --printed " + p.string() + " --csv " + csv.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, p.string() + ":3:3: area_m2: must be a number from 1 to 1e+08 (got '5e-324')\n");
  EXPECT_FALSE(fs::exists(csv));
}

TEST(Table1Input, AQuotedTranscriptionWithCrlfReadsAsThePlainOne) {
  // The built-in Table 1 saved by a spreadsheet: every field quoted, CRLF line ends, a BOM.
  const fs::path plain_csv = scratch() / "t1_plain.csv", quoted_csv = scratch() / "t1_quoted_out.csv";
  const std::string src = slurp(std::string(TILLSIM_SOURCE_DIR) + "/scenarios/paper/table1_printed.csv");
  std::string quoted = "\xEF\xBB\xBF";
  for (std::size_t a = 0, b; a < src.size(); a = b + 1) {
    b = src.find('\n', a);
    if (b == std::string::npos) b = src.size();
    const std::string line = src.substr(a, b - a);
    if (line.empty() || line[0] == '#') continue;
    std::string q = "\"";
    for (char c : line) q += c == ',' ? std::string("\",\"") : std::string(1, c);
    quoted += q + "\"\r\n";
  }
  const auto p = write("t1_quoted.csv", quoted);
  ASSERT_EQ(tillsim("table1 --csv " + plain_csv.string()).rc, 0);
  const auto r = tillsim("table1 --printed " + p.string() + " --csv " + quoted_csv.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(slurp(quoted_csv), slurp(plain_csv));
}

// ---- turn and closed-form: the extremes of every option stay finite ----

TEST(NumericInput, TurnAndClosedFormAtTheEndsOfTheirRangesPrintOnlyFiniteNumbers) {
  // The smallest and largest values each option accepts (a regression guard: these printed finite
  // numbers when audited).
  for (const char* type : {"u", "omega", "figure8", "v", "fishtail", "rs_ccc", "hook_away", "hook_toward", "corner_round", "corner_reverse", "corner_loop"})
    for (const char* radius : {"1e-300", "2.65", "10000"})
      for (const char* x : {"0", "1e-300", "10000"}) {
        const auto r = tillsim(std::string("turn --json --type ") + type + " --radius-m " + radius + " --interval-m " + x);
        if (r.rc != 0) {
          EXPECT_EQ(r.rc, 2) << r.err;  // outside the type's domain
          continue;
        }
        EXPECT_EQ(first_bad_number(json::parse(r.out), {}), "") << type << " " << radius << " " << x;
      }
  for (const char* w : {"14.7", "10000"})
    for (const char* radius : {"1e-300", "100"})
      for (const char* section : {"0.7", "10000"}) {
        const auto r = tillsim(std::string("closed-form --json --width-m ") + w + " --length-m 10000 --turn-radius-m " + radius +
                               " --section-m " + section);
        if (r.rc != 0) {
          EXPECT_EQ(r.rc, 2) << r.err;
          continue;
        }
        EXPECT_EQ(first_bad_number(json::parse(r.out), {"published", "exact", "repaired"}), "") << w << " " << radius;
      }
}

}  // namespace
