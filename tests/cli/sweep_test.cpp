// `tillsim sweep` and `tillsim merge` end to end: thread counts, shards, kills and resumes give the
// same bytes (CSV, meta.json, sums); damaged parts and partial files are refused naming the first
// damaged line; skipped points; rows against `tillsim run`; every error of a sweep file at once;
// the CSV as other tools read it; the progress bar on a terminal.
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <spawn.h>
#include <sys/ioctl.h>

#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <tuple>
#include <random>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"

extern char** environ;

namespace {

using namespace tillsim_test;

std::string sweep_file(const std::string& name) { return scenario_path("sweeps/" + name); }

/// Writes a sweep file into the scratch folder, its base the paper's default scenario.
std::string write_sweep(const std::string& name, const std::string& body) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << "schema_version: 1\nname: " << name << "\nscenario: " << scenario_path("paper/default.yaml") << "\n"
                   << body;
  return p.string();
}

/// A CSV and its two sidecars, as bytes.
struct Set {
  std::string csv, meta, sums;
  bool operator==(const Set&) const = default;
};
Set set_of(const fs::path& csv) { return {slurp(csv), slurp(csv.string() + ".meta.json"), slurp(csv.string() + ".sums")}; }
void write_set(const fs::path& csv, const Set& s) {
  std::ofstream(csv, std::ios::binary) << s.csv;
  std::ofstream(csv.string() + ".meta.json", std::ios::binary) << s.meta;
  std::ofstream(csv.string() + ".sums", std::ios::binary) << s.sums;
}
bool any_of_set_exists(const fs::path& csv) {
  return fs::exists(csv) || fs::exists(csv.string() + ".meta.json") || fs::exists(csv.string() + ".sums");
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) out.push_back(cell), cell.clear();
    else cell += c;
  }
  out.push_back(cell);
  return out;
}

TEST(Sweep, APlotOfItsResultHasALinePerColumnAndGroup) {
  // The taper study (five tapers, every method): its total per method against the taper, and the
  // chosen total by method; one legend entry per line, the file whole.
  const auto dir = scratch();
  const auto csv = (dir / "taper.csv").string(), svg = (dir / "taper.svg").string();
  ASSERT_EQ(tillsim("sweep " + scenario_path("studies/taper.yaml") + " --out " + csv + " -q -j 1").rc, 0);
  const auto r = tillsim("plot " + csv + " --x field.taper --y mixed_s,back_s,semi_continuous_s,continuous_s --out " + svg);
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string text = slurp(svg);
  EXPECT_TRUE(text.ends_with("</svg>\n")) << text.substr(text.size() > 40 ? text.size() - 40 : 0);
  for (const char* m : {"mixed_s", "back_s", "semi_continuous_s", "continuous_s"})
    EXPECT_NE(text.find(fmt::format("data-name=\"{}\"", m)), std::string::npos) << m;
  EXPECT_NE(text.find("field.taper"), std::string::npos);
  EXPECT_NE(text.find("mixed, back, semi continuous, continuous (s)"), std::string::npos);
  // One line per method that was chosen somewhere (mixed at the small tapers, semi-continuous else).
  const auto by = tillsim("plot " + csv + " --x field.taper --y total_s --by method --out " + svg);
  ASSERT_EQ(by.rc, 0) << by.err;
  EXPECT_NE(slurp(svg).find("data-name=\"method = semi_continuous\""), std::string::npos);
  // A column the file lacks: exit 2, its columns named; a file that is not CSV: exit 3.
  const auto bad = tillsim("plot " + csv + " --x field.taper --y total_min --out " + svg);
  EXPECT_EQ(bad.rc, 2);
  EXPECT_NE(bad.err.find("has no column 'total_min' (its columns: point, field.taper,"), std::string::npos) << bad.err;
  // A heatmap of the taper against the width (50 m for every point): one row of cells; without
  // --z it is a usage error.
  const auto map = tillsim("plot " + csv + " --heatmap --x field.taper --y width_m --z total_s --out " + svg);
  ASSERT_EQ(map.rc, 0) << map.err;
  EXPECT_NE(slurp(svg).find("class=\"cell\""), std::string::npos);
  EXPECT_EQ(tillsim("plot " + csv + " --heatmap --x field.taper --y width_m --out " + svg).rc, 2);
  std::ofstream(dir / "broken.csv") << "a,b\n1,2,3\n";
  EXPECT_EQ(tillsim("plot " + (dir / "broken.csv").string() + " --x a --y b --out " + svg).rc, 3);
}

TEST(Sweep, ThreadCountsGiveTheSameBytes) {
  const fs::path a = scratch() / "j1.csv", b = scratch() / "j2.csv";
  ASSERT_EQ(tillsim("sweep " + sweep_file("table1-grid.yaml") + " -j 1 --out " + a.string()).rc, 0);
  const auto r = tillsim("sweep " + sweep_file("table1-grid.yaml") + " -j 2 --out " + b.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");  // no progress bar when stderr is not a terminal
  EXPECT_EQ(set_of(a), set_of(b));
  const auto rows = lines_of(slurp(a));
  ASSERT_EQ(rows.size(), 101u);  // header, 100 points: no comment line
  EXPECT_EQ(rows[0].rfind("point,ratio,area_m2,width_m,length_m,status,reason,method,total_s,total_h,h_per_ha,", 0), 0u) << rows[0];
  EXPECT_EQ(lines_of(slurp(a.string() + ".sums")).size(), 101u);  // a checksum for every line
  const auto meta = nlohmann::json::parse(slurp(a.string() + ".meta.json"));
  EXPECT_EQ(meta["points"], 100);
  EXPECT_EQ(meta["rows"], 100);
  EXPECT_EQ(meta["shard_count"], 1);
  EXPECT_EQ(meta["name"], "Table 1 grid");
  EXPECT_EQ(meta["columns"].size(), split(rows[0]).size());
}

TEST(Sweep, OneThreadIsSingular) {
  const auto r = tillsim("sweep " + sweep_file("table1-grid.yaml") + " -j 1 --out " + (scratch() / "one.csv").string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("(1 thread)\n"), std::string::npos) << r.out;
}

TEST(Sweep, SkippedPointsAreRowsWithTheirReason) {
  // Table 1's blank cells: W = √(A/ratio) < 2l + b = 14.7 m, 7 of the 100 fields (docs/errata.md, Blank cells).
  const fs::path a = scratch() / "t1.csv";
  ASSERT_EQ(tillsim("sweep " + sweep_file("table1-grid.yaml") + " --out " + a.string()).rc, 0);
  int skipped = 0;
  for (const auto& l : lines_of(slurp(a))) {
    if (l.find(",skipped,") == std::string::npos) continue;
    ++skipped;
    EXPECT_NE(l.find("field.width_m: must be ≥ 2·field.headland_m + implement.width_m = 14.7 m"), std::string::npos) << l;
  }
  EXPECT_EQ(skipped, 7);
}

TEST(Sweep, ShardsMergeIntoTheUnshardedFileAndMergeRefusesBadSets) {
  const fs::path whole = scratch() / "whole.csv", part = scratch() / "part.csv";
  ASSERT_EQ(tillsim("sweep " + sweep_file("table1-grid.yaml") + " --out " + whole.string()).rc, 0);
  for (int k = 0; k < 3; ++k)
    ASSERT_EQ(tillsim("sweep " + sweep_file("table1-grid.yaml") + " --shard " + std::to_string(k) + "/3 --out " + part.string()).rc, 0);
  auto p = [&](int k) { return (scratch() / ("part.part-" + std::to_string(k) + "-of-3.csv")).string(); };
  const fs::path merged = scratch() / "merged.csv";
  auto r = tillsim("merge " + p(2) + " " + p(0) + " " + p(1) + " --out " + merged.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(set_of(merged), set_of(whole));  // the CSV, its meta.json and its checksums
  r = tillsim("merge " + p(0) + " " + p(2) + " --out " + merged.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find("missing shard 1/3"), std::string::npos) << r.err;
  r = tillsim("merge " + p(0) + " " + p(1) + " " + p(1) + " " + p(2) + " --out " + merged.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find("shard 1/3 again"), std::string::npos) << r.err;
  // A part of another sweep (another axis) is named.
  const std::string other = write_sweep("other.yaml", "axes:\n  ratio: [1, 2]\n  area_m2: [5000]\n");
  const fs::path op = scratch() / "o.csv";
  ASSERT_EQ(tillsim("sweep " + other + " --shard 1/3 --out " + op.string()).rc, 0);
  r = tillsim("merge " + p(0) + " " + (scratch() / "o.part-1-of-3.csv").string() + " " + p(2) + " --out " + merged.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find("a part of another sweep"), std::string::npos) << r.err;
  EXPECT_EQ(set_of(merged), set_of(whole));  // the failed merges left the files alone
  EXPECT_FALSE(fs::exists(scratch() / "merged.csv.partial"));
}

/// Starts tillsim with `args`; returns its pid.
pid_t spawn(const std::vector<std::string>& args) {
  std::vector<std::string> all{TILLSIM_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  posix_spawn(&pid, TILLSIM_EXE, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

TEST(Sweep, KilledAtRandomMomentsAndResumedItLosesAndDoublesNothing) {
  // 3000 fields, best of four methods: a second or two of work (more under the sanitizers), killed
  // again and again with SIGKILL, SIGTERM or SIGINT after a random delay, then resumed, until it
  // completes.
  const std::string sw = write_sweep("kill.yaml", "set: {plan.peripheral: best}\naxes:\n  ratio: {from: 1, to: 10, count: 50}\n"
                                                  "  area_m2: {from: 2000, to: 10000, count: 60}\n");
  const fs::path ref = scratch() / "ref.csv", out = scratch() / "killed.csv";
  ASSERT_EQ(tillsim("sweep " + sw + " --out " + ref.string()).rc, 0);
  std::mt19937 rng(20261213);  // the delays vary with it; the machine's speed varies the rest
  std::uniform_int_distribution<int> delay_ms(5, 100), which(0, 2);
  const int signals[] = {SIGKILL, SIGTERM, SIGINT};
  int kills = 0, interrupted = 0;
  for (int round = 0; round < 60 && !fs::exists(out); ++round) {
    std::vector<std::string> args{"sweep", sw, "--out", out.string(), "-q"};
    if (fs::exists(out.string() + ".partial")) args.push_back("--resume");
    const pid_t pid = spawn(args);
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    if (::kill(pid, signals[which(rng)]) == 0) ++kills;
    int status = 0;
    ::waitpid(pid, &status, 0);
    // Exit 0 (finished first), 130 (stopped by SIGINT/SIGTERM) or killed: nothing else.
    if (WIFEXITED(status)) {
      EXPECT_TRUE(WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 130) << WEXITSTATUS(status);
    }
    interrupted += WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 130);
  }
  if (!fs::exists(out)) {
    ASSERT_EQ(tillsim("sweep " + sw + " --out " + out.string() + " --resume -q").rc, 0);
  }
  EXPECT_GT(kills, 0);
  EXPECT_GT(interrupted, 0);  // at least one run really was cut short
  EXPECT_EQ(set_of(out), set_of(ref));
  EXPECT_FALSE(any_of_set_exists(out.string() + ".partial"));
}

TEST(Sweep, APartialFileIsNeverOverwrittenWithoutResume) {
  const std::string sw = write_sweep("p.yaml", "axes:\n  area_m2: [4000, 5000]\n");
  const fs::path out = scratch() / "p.csv";
  std::ofstream(out.string() + ".partial") << "# not ours\n";
  auto r = tillsim("sweep " + sw + " --out " + out.string());
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("holds an interrupted run; continue it with --resume"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out.string() + ".partial"), "# not ours\n");
  r = tillsim("sweep " + sw + " --out " + out.string() + " --resume");
  EXPECT_EQ(r.rc, 3);  // no sidecar: not a partial file of a sweep
  EXPECT_NE(r.err.find("p.csv.partial.meta.json: cannot open: No such file or directory"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out.string() + ".partial"), "# not ours\n");
  // An --out that is a folder is refused before any work (by the rule of every output option).
  fs::create_directories(scratch() / "dir.csv");
  const std::string is_a_directory = "tillsim: --out: must name a file, and this is a directory (got '" + (scratch() / "dir.csv").string() + "')\n";
  r = tillsim("sweep " + sw + " --out " + (scratch() / "dir.csv").string());
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, is_a_directory);
  ASSERT_EQ(tillsim("sweep " + sw + " -q --out " + (scratch() / "pp.csv").string()).rc, 0);
  r = tillsim("merge " + (scratch() / "pp.csv").string() + " --out " + (scratch() / "dir.csv").string());
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, is_a_directory);
}

TEST(Sweep, ClearanceAskedForAddsItsColumnsWhichAreWhatTillsimRunSays) {
  // `set` asks for clearance: the default outputs gain the row's and every method's leaving count
  // and worst clearance, each what `tillsim run` reports for that field (the paper's machine
  // leaves at 7 m and fits at 9.44 m with every method, docs/validation.md §5).
  const auto sw = write_sweep("clear.yaml", "set: {clearance.mode: report}\naxes: {field.headland_m: [7, 9.44], "
                                             "plan.peripheral: [best, mixed]}\n");
  const fs::path out = scratch() / "clear.csv";
  ASSERT_EQ(tillsim("sweep " + sw + " -q --out " + out.string()).rc, 0);
  const auto rows = lines_of(slurp(out));
  ASSERT_EQ(rows.size(), 5u);
  const auto header = split(rows[0]);
  const auto col = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << name;
    return at - header.begin();
  };
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto c = split(rows[i]);
    const auto r = tillsim("run " + scenario_path("paper/default.yaml") + " --set field.headland_m=" + c[col("field.headland_m")] +
                           " --set plan.peripheral=" + c[col("plan.peripheral")] + " --summary-json -");
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(std::stoul(c[col("leaving_field")]), j["clearance"]["leaving_field"].get<std::size_t>()) << rows[i];
    EXPECT_NEAR(std::stod(c[col("worst_clearance_m")]), j["clearance"]["worst"]["min_clearance_m"].get<double>(), 1e-9) << rows[i];
    EXPECT_EQ(c[col("leaving_field")] == "0", c[col("field.headland_m")] == "9.44") << rows[i];
    // A method that did not run has empty cells; mixed ran in every row.
    EXPECT_FALSE(c[col("mixed_leaving_field")].empty());
    EXPECT_EQ(c[col("back_leaving_field")].empty(), c[col("plan.peripheral")] == "mixed") << rows[i];
  }
  // An axis may ask for it too; its `off` points leave the cells empty.
  const auto ax = write_sweep("clear_axis.yaml", "axes: {clearance.mode: [off, report]}\noutputs: [totals, clearance]\n");
  ASSERT_EQ(tillsim("sweep " + ax + " -q --out " + (scratch() / "clear_axis.csv").string()).rc, 0);
  const auto a = lines_of(slurp(scratch() / "clear_axis.csv"));
  ASSERT_EQ(a.size(), 3u);
  EXPECT_TRUE(a[0].ends_with(",leaving_field,worst_clearance_m")) << a[0];
  EXPECT_TRUE(a[1].ends_with(",,")) << a[1];
  EXPECT_NE(a[2].find(",36,-2.43620182861"), std::string::npos) << a[2];
  // Without either, asking for the group is an error naming both ways.
  const auto none = write_sweep("clear_none.yaml", "axes: {field.headland_m: [7]}\noutputs: [clearance]\n");
  const auto r = tillsim("sweep " + none + " --out " + (scratch() / "clear_none.csv").string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find("needs set: {clearance.mode: report} or an axis clearance.mode"), std::string::npos) << r.err;
}

TEST(Sweep, EveryRowsTotalIsWhatTillsimRunGives) {
  const fs::path a = scratch() / "rows.csv";
  ASSERT_EQ(tillsim("sweep " + sweep_file("table1-grid.yaml") + " --out " + a.string()).rc, 0);
  const auto rows = lines_of(slurp(a));
  const auto header = split(rows[0]);
  const auto col = [&](const char* name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
  int compared = 0;
  for (std::size_t i = 1; i < rows.size(); i += 9) {
    const auto c = split(rows[i]);
    if (c[col("status")] != "ok") continue;
    const auto r = tillsim("run " + scenario_path("paper/default.yaml") + " --set field.width_m=" + c[col("width_m")] +
                           " --set field.length_m=" + c[col("length_m")] + " --set clearance.mode=off --summary-json -");
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    // W and L go through 12 significant digits on the way: the totals agree to 1e-9.
    EXPECT_NEAR(std::stod(c[col("total_s")]), j["total_s"].get<double>(), 1e-9 * j["total_s"].get<double>()) << rows[i];
    EXPECT_EQ(c[col("method")], j["method"].get<std::string>());
    EXPECT_NEAR(std::stod(c[col("exact_s")]), j["closed_form"]["exact_s"].get<double>(), 1e-6) << rows[i];
    // Hours and hours per hectare by hand from the row's own seconds and field (12 digits each).
    const double total_s = std::stod(c[col("total_s")]);
    const double area_ha = std::stod(c[col("width_m")]) * std::stod(c[col("length_m")]) / 1e4;
    EXPECT_NEAR(std::stod(c[col("total_h")]), total_s / 3600, 1e-11 * total_s / 3600) << rows[i];
    EXPECT_NEAR(std::stod(c[col("h_per_ha")]), total_s / 3600 / area_ha, 1e-9 * total_s / 3600 / area_ha) << rows[i];
    ++compared;
  }
  EXPECT_GE(compared, 9);
}

/// Runs a sweep file with `yaml` and expects exit 3 with each of `wants` in stderr, where "@"
/// stands for the file's path.
void expect_sweep_errors(const std::string& name, const std::string& yaml, const std::vector<std::string>& wants) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << yaml;
  const auto r = tillsim("sweep " + p.string() + " --out " + (scratch() / (name + ".csv")).string());
  EXPECT_EQ(r.rc, 3);
  for (std::string want : wants) {
    if (want.rfind('@', 0) == 0) want = p.string() + want.substr(1);
    EXPECT_NE(r.err.find(want), std::string::npos) << want << "\n--- got:\n" << r.err;
  }
}

TEST(Sweep, EveryErrorOfASweepFileAtOnce) {
  expect_sweep_errors("bad.yaml",
                      "schema_version: 1\n"
                      "scenario: no/such.yaml\n"
                      "set: {plan.peripheral: fastest, field.widht_m: 3}\n"
                      "axes:\n"
                      "  ratio: {from: 3, to: 1, step: 1}\n"
                      "  area_m2: [1000, -5]\n"
                      "  field.width_m: [30]\n"
                      "  plan.turn_policy: {from: 1, to: 2, count: 2}\n"
                      "outputs: [totals, speed]\n"
                      "extra: 1\n",
                      {"@:3:24: set.plan.peripheral: must be one of mixed, back, semi_continuous, continuous, best (got fastest)",
                       "@:3:33: set: unknown key 'field.widht_m' (did you mean 'field.width_m'?)",
                       "@:5:24: axes.ratio.to: must be ≥ from = 3 (got 1)", "@:6:19: axes.area_m2: must be a finite number > 0 and ≤ 100000000 (got -5)",
                       "@:7:3: axes.field.width_m: cannot be varied with ratio, area_m2 or area_ha, which set it",
                       "@:8:3: axes.plan.turn_policy: a range needs a number key; list the values instead",
                       "@:9:19: outputs: unknown group 'speed'", "@:10:1: unknown key 'extra'",
                       // The base that cannot be opened is located at the scenario: value, with the system's reason.
                       "@:2:11: scenario: " + (scratch() / "no/such.yaml").string() + ": cannot open: No such file or directory"});
}

TEST(Sweep, ABaseScenarioThatIsAFolderIsLocatedToo) {
  fs::create_directories(scratch() / "folder.yaml");
  expect_sweep_errors("dir.yaml", "schema_version: 1\nname: x\nscenario:   folder.yaml\naxes:\n  ratio: [1]\n",
                      {"@:3:13: scenario: " + (scratch() / "folder.yaml").string() + ": cannot open: is a directory"});
}

TEST(Sweep, RepeatedKeysLineBreaksAndImpossibleRangesAreErrors) {
  expect_sweep_errors("bad2.yaml",
                      "schema_version: 1\n"
                      "set: {plan.peripheral: best, plan.peripheral: back}\n"
                      "axes:\n"
                      "  ratio: {from: 1, from: 2, to: 3, step: 1}\n"
                      "  tractor.name: [\"x\\ny\"]\n"
                      "  plan.mixed_headland_strips: {from: 1, to: 2, step: 0.5}\n"
                      "  field.headland_m: {from: 5, to: 9, count: 1}\n",
                      {"@:2:30: set: duplicate key 'plan.peripheral' (first at line 2)",
                       "@:4:20: axes.ratio: duplicate key 'from' (first at line 4)", "@:5:18: axes.tractor.name: must not hold a line break",
                       "@:6:3: axes.plan.mixed_headland_strips: an integer key takes whole values (the range gives 1.5)",
                       "@:7:45: axes.field.headland_m.count: 1 value cannot span from 5 to 9"});
}

TEST(Sweep, APartialCutInItsHeaderResumesAndANameMayLookLikeAField) {
  // A kill while the header is written leaves a prefix of it without its checksum; --resume
  // starts afresh. A name holding " shard=" is the name, nothing else.
  const std::string file = (scratch() / "n.yaml").string();
  std::ofstream(file) << "schema_version: 1\nname: grid shard=1/2 points=7\nscenario: " << scenario_path("paper/default.yaml")
                      << "\naxes:\n  area_m2: [4000, 5000, 6000]\n";
  const fs::path ref = scratch() / "nref.csv", out = scratch() / "ncut.csv";
  ASSERT_EQ(tillsim("sweep " + file + " --out " + ref.string()).rc, 0);
  const Set whole = set_of(ref);
  write_set(out.string() + ".partial", {whole.csv.substr(0, 25), whole.meta, ""});  // inside the header, no checksum yet
  const auto r = tillsim("sweep " + file + " --out " + out.string() + " --resume");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(set_of(out), whole);
  EXPECT_EQ(nlohmann::json::parse(whole.meta)["name"], "grid shard=1/2 points=7");
  // The result reads back (merge of one whole file is itself).
  const fs::path merged = scratch() / "nmerged.csv";
  ASSERT_EQ(tillsim("merge " + out.string() + " --out " + merged.string()).rc, 0);
  EXPECT_EQ(set_of(merged), whole);
}

// ---------------------------------------------------------------------------------------------
// The part files: sidecars, checksums, limits.

/// Byte offsets where each line of `text` starts, and its end.
std::vector<std::size_t> line_starts(const std::string& text) {
  std::vector<std::size_t> at{0};
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') at.push_back(i + 1);
  return at;  // the last is text.size() when it ends with a newline
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(SweepFiles, HugeNumbersInAMetaAreLocatedErrorsCheckedBeforeAnyWork) {
  // Reproduced with the id line of before: points=1e30 was a float-to-integer overflow under UBSan
  // and "more rows than the 0 of this shard" in Release; shard=0/1e30 divided by zero (SIGFPE);
  // shard=0/1e9 allocated by the shard count (OOM-killed at 22.6 GB) and 0/1e18 threw
  // std::bad_alloc (exit 1). Positions: the meta as tillsim writes it, one key a line.
  const fs::path part = scratch() / "big.csv";
  ASSERT_EQ(tillsim("sweep " + sweep_file("table1-grid.yaml") + " --shard 0/2 -q --out " + part.string()).rc, 0);
  const fs::path csv = scratch() / "big.part-0-of-2.csv";
  const Set good = set_of(csv);
  struct Case {
    std::string from, to, want;
  };
  const std::vector<Case> cases{
      {"\"points\": 100", "\"points\": 1e30", ":6:13: points: must be a whole number from 0 to 100000000 (got 1e+30)"},
      {"\"points\": 100", "\"points\": -1", ":6:13: points: must be a whole number from 0 to 100000000 (got -1)"},
      {"\"shard_count\": 2", "\"shard_count\": 1e30", ":8:18: shard_count: must be a whole number from 1 to 1000 (got 1e+30)"},
      {"\"shard_count\": 2", "\"shard_count\": 1000000000", ":8:18: shard_count: must be a whole number from 1 to 1000 (got 1000000000)"},
      {"\"shard_count\": 2", "\"shard_count\": 1000000000000000000",
       ":8:18: shard_count: must be a whole number from 1 to 1000 (got 1000000000000000000)"},
      {"\"rows\": 50", "\"rows\": 51", ":9:11: rows: must be the 50 rows of shard 0/2 of 100 points (got 51)"},
      // Found by fuzzing: a number beyond a double escaped the JSON parser as an exception (abort).
      {"\"shard_count\": 2", "\"shard_count\": 1e+393", ":8:18: not valid JSON: the number 1e+393 is beyond the range of a double"},
  };
  for (const auto& c : cases) {
    const Set bad{good.csv, replaced(good.meta, c.from, c.to), good.sums};
    write_set(csv, bad);
    const auto t0 = std::chrono::steady_clock::now();
    auto r = tillsim("merge " + csv.string() + " --out " + (scratch() / "bigm.csv").string());
    EXPECT_EQ(r.rc, 3) << c.to;
    EXPECT_NE(r.err.find(csv.string() + ".meta.json" + c.want), std::string::npos) << c.to << "\n" << r.err;
    EXPECT_FALSE(any_of_set_exists(scratch() / "bigm.csv"));
    // The same meta on a partial file given to --resume.
    write_set(csv.string() + ".partial", bad);
    fs::remove(csv);
    r = tillsim("sweep " + sweep_file("table1-grid.yaml") + " --shard 0/2 --resume -q --out " + part.string());
    EXPECT_EQ(r.rc, 3) << c.to;
    EXPECT_NE(r.err.find(csv.string() + ".partial.meta.json" + c.want), std::string::npos) << c.to << "\n" << r.err;
    EXPECT_EQ(set_of(csv.string() + ".partial"), bad);  // left as it was
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(20)) << c.to;
    fs::remove(csv.string() + ".partial"), fs::remove(csv.string() + ".partial.meta.json"), fs::remove(csv.string() + ".partial.sums");
  }
  // The shard count of --shard has the same limit, a usage error.
  const auto r = tillsim("sweep " + sweep_file("table1-grid.yaml") + " --shard 0/1001 --out " + part.string());
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--shard: must be K/N with 0 ≤ K < N ≤ 1000 (got '0/1001')"), std::string::npos) << r.err;
}

TEST(SweepFiles, AMetaOfAnotherSweepShardLayoutOrDamagedJsonIsRefused) {
  const fs::path whole = scratch() / "mw.csv", part = scratch() / "mp.csv";
  ASSERT_EQ(tillsim("sweep " + sweep_file("table1-grid.yaml") + " -q --out " + whole.string()).rc, 0);
  const Set good = set_of(whole);
  const std::string other = write_sweep("mother.yaml", "axes:\n  ratio: [1, 2]\n  area_m2: [5000]\n");
  const fs::path other_out = scratch() / "mo.csv";
  ASSERT_EQ(tillsim("sweep " + other + " -q --out " + other_out.string()).rc, 0);
  const std::string other_id = nlohmann::json::parse(slurp(other_out.string() + ".meta.json"))["sweep_id"];
  const std::string id = nlohmann::json::parse(good.meta)["sweep_id"];
  // Another sweep's partial file (its own checksums match its rows) is not resumed.
  const fs::path out = scratch() / "mr.csv";
  write_set(out.string() + ".partial", set_of(other_out));
  auto r = tillsim("sweep " + sweep_file("table1-grid.yaml") + " --resume -q --out " + out.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find(out.string() + ".partial.meta.json:4:15: sweep_id: " + other_id + " here, but " + sweep_file("table1-grid.yaml") +
                       " gives " + id),
            std::string::npos)
      << r.err;
  // Nor a finished target of another sweep.
  fs::remove(out.string() + ".partial");
  write_set(out, set_of(other_out));
  r = tillsim("sweep " + sweep_file("table1-grid.yaml") + " --resume -q --out " + out.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find(out.string() + ".meta.json:4:15: sweep_id: "), std::string::npos) << r.err;
  // Another shard layout in one merge.
  for (const char* k : {"0/3", "1/2"}) ASSERT_EQ(tillsim("sweep " + sweep_file("table1-grid.yaml") + " -q --shard " + k + " --out " + part.string()).rc, 0);
  r = tillsim("merge " + (scratch() / "mp.part-0-of-3.csv").string() + " " + (scratch() / "mp.part-1-of-2.csv").string() + " --out " +
              (scratch() / "mm.csv").string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find("mp.part-1-of-2.csv.meta.json:8:18: shard 1/2, but " + (scratch() / "mp.part-0-of-3.csv").string() + " is shard 0/3"),
            std::string::npos)
      << r.err;
  // Damaged JSON, an unknown key, a missing key: located; every problem at once.
  struct Case {
    std::string meta, want;
  };
  const std::vector<Case> cases{
      {good.meta.substr(0, 40), ".meta.json:3:10: not valid JSON: syntax error while parsing object key - invalid string: missing closing quote"},
      {replaced(good.meta, "\"rows\"", "\"rowz\""), ".meta.json:9:11: unknown key 'rowz'"},
      {replaced(good.meta, "\"rows\"", "\"rowz\""), ".meta.json:1:1: rows: required key is missing"},
      {replaced(good.meta, "\"format_version\": 1", "\"format_version\": 2"), ".meta.json:3:21: format_version: must be a whole number from 1 to 1 (got 2)"},
      {replaced(good.meta, "\"sweep_id\": \"", "\"sweep_id\": \"x"), ".meta.json:4:15: sweep_id: must be 16 hex digits"},
      {replaced(good.meta, "{\n", "{\n  \"points\": 7,\n"), ".meta.json:7:13: duplicate key 'points'"},
      {std::string("[1, 2]\n"), ".meta.json:1:1: must be a JSON object"},
      {std::string(70000, ' '), ".meta.json: larger than 64 KiB, the limit for this kind of input file: refused"},
  };
  const fs::path d = scratch() / "md.csv";
  for (const auto& c : cases) {
    write_set(d, {good.csv, c.meta, good.sums});
    r = tillsim("merge " + d.string() + " --out " + (scratch() / "mdm.csv").string());
    EXPECT_EQ(r.rc, 3) << c.want;
    EXPECT_NE(r.err.find(d.string() + c.want), std::string::npos) << c.want << "\n" << r.err;
  }
}

/// Each way a finished file set can be damaged, with the message it gets (the line named).
struct Damage {
  const char* what;
  std::function<Set(const Set&)> damage;
  std::string want;  ///< after "FILE" (the CSV unless it starts with ".")
};

std::vector<Damage> damages() {
  // The Table 1 grid: 100 rows, line n + 2 is the row of point n.
  auto in_line = [](const Set& s, int line, const std::function<void(std::string&)>& edit) {
    Set t = s;
    const auto at = line_starts(t.csv);
    std::string l = t.csv.substr(at[line - 1], at[line] - at[line - 1]);
    edit(l);
    t.csv.replace(at[line - 1], at[line] - at[line - 1], l);
    return t;
  };
  return {
      {"a digit changed", [=](const Set& s) { return in_line(s, 5, [](std::string& l) { l[l.size() - 2] = l[l.size() - 2] == '1' ? '2' : '1'; }); },
       ":5:1: the row of point 3 does not match its checksum"},
      {"; for ,", [=](const Set& s) { return in_line(s, 10, [](std::string& l) { l[l.find(',')] = ';'; }); },
       ":10:1: the row of point 8 does not match its checksum"},
      {"a NUL byte", [=](const Set& s) { return in_line(s, 20, [](std::string& l) { l[3] = '\0'; }); },
       ":20:1: the row of point 18 does not match its checksum"},
      {"a 0xFF byte", [=](const Set& s) { return in_line(s, 30, [](std::string& l) { l[4] = '\xff'; }); },
       ":30:1: the row of point 28 does not match its checksum"},
      {"a garbage row", [=](const Set& s) { return in_line(s, 41, [](std::string& l) { l = "garbage,,\n" + l; }); },
       ":41:1: the row of point 39 does not match its checksum"},
      {"a row gone", [=](const Set& s) { return in_line(s, 50, [](std::string& l) { l.clear(); }); },
       ":50:1: the row of point 48 does not match its checksum"},
      {"the header changed", [=](const Set& s) { return in_line(s, 1, [](std::string& l) { l[0] = 'P'; }); },
       ":1:1: the header line does not match its checksum"},
      {"the name in the meta changed",
       [](const Set& s) { return Set{s.csv, replaced(s.meta, "Table 1 grid", "Table 2 grid"), s.sums}; },
       ":1:1: the header line does not match its checksum (" },
      {"a checksum changed",
       [](const Set& s) {
         Set t = s;
         t.sums[6 * 17] = t.sums[6 * 17] == 'a' ? 'b' : 'a';
         return t;
       },
       ":7:1: the row of point 5 does not match its checksum"},
      {"a checksum line that is not one",
       [](const Set& s) {
         Set t = s;
         t.sums[8 * 17 + 3] = 'g';
         return t;
       },
       ".sums:9:1: not a checksum line (16 hex digits)"},
      {"the last row torn", [](const Set& s) { return Set{s.csv.substr(0, s.csv.size() - 5), s.meta, s.sums}; },
       ":101:1: incomplete: 99 of the 100 rows of shard 0/1 (a torn line)"},
      {"bytes after the last row", [](const Set& s) { return Set{s.csv + "0,1", s.meta, s.sums}; }, ":102:1: bytes after the last row of the shard"},
      {"a checksum more", [](const Set& s) { return Set{s.csv, s.meta, s.sums + s.sums.substr(0, 17)}; },
       ".sums: 1734 bytes, more than the checksums of a part of 100 rows take (1717: 17 a line, header included)"},
      {"checksums cut short", [](const Set& s) { return Set{s.csv, s.meta, s.sums.substr(0, 60 * 17)}; },
       ":61:1: incomplete: 59 of the 100 rows of shard 0/1 (no checksum for it)"},
  };
}

TEST(SweepFiles, ADamagedPartOrTargetIsRefusedNamingItsFirstDamagedLine) {
  // Reproduced: merge and --resume checked only each row's "N," prefix and accepted all of these
  // (exit 0) but the torn and extra rows, so the result differed from an uninterrupted run.
  const fs::path ref = scratch() / "dref.csv";
  ASSERT_EQ(tillsim("sweep " + sweep_file("table1-grid.yaml") + " -q --out " + ref.string()).rc, 0);
  const Set good = set_of(ref);
  const fs::path part = scratch() / "dpart.csv", out = scratch() / "dmerged.csv", target = scratch() / "dtarget.csv";
  for (const auto& d : damages()) {
    const Set bad = d.damage(good);
    ASSERT_NE(bad, good) << d.what;
    const std::string want = part.string() + d.want;
    write_set(part, bad);
    auto r = tillsim("merge " + part.string() + " --out " + out.string());
    EXPECT_EQ(r.rc, 3) << d.what;
    EXPECT_NE(r.err.find(want), std::string::npos) << d.what << "\n" << r.err;
    EXPECT_FALSE(any_of_set_exists(out)) << d.what;
    // A finished target so damaged is not taken for complete by --resume, and is left alone.
    write_set(target, bad);
    r = tillsim("sweep " + sweep_file("table1-grid.yaml") + " --resume -q --out " + target.string());
    EXPECT_EQ(r.rc, 3) << d.what;
    const std::string want_target = target.string() + d.want;
    if (std::string(d.what) != "the name in the meta changed") {  // refused by the sweep file's name first
      EXPECT_NE(r.err.find(want_target), std::string::npos) << d.what << "\n" << r.err;
    }
    EXPECT_EQ(set_of(target), bad) << d.what;
  }
}

TEST(SweepFiles, ADamagedPartialFileIsRefusedAndATornOneResumes) {
  const fs::path ref = scratch() / "pref.csv", out = scratch() / "pout.csv";
  ASSERT_EQ(tillsim("sweep " + sweep_file("table1-grid.yaml") + " -q --out " + ref.string()).rc, 0);
  const Set good = set_of(ref);
  const fs::path partial = out.string() + ".partial";
  const auto at = line_starts(good.csv);
  // 40 rows kept with their checksums; a digit of row 10 (line 12) changed.
  Set cut{good.csv.substr(0, at[41]), good.meta, good.sums.substr(0, 41 * 17)};
  Set bad = cut;
  bad.csv[at[12] - 3] = bad.csv[at[12] - 3] == '1' ? '2' : '1';
  write_set(partial, bad);
  auto r = tillsim("sweep " + sweep_file("table1-grid.yaml") + " --resume -q --out " + out.string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find(partial.string() + ":12:1: the row of point 10 does not match its checksum (" + partial.string() + ".sums line 12)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(set_of(partial), bad);
  // A partial file given to merge is incomplete, said so.
  write_set(partial, cut);
  r = tillsim("merge " + partial.string() + " --out " + (scratch() / "pm.csv").string());
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find(partial.string() + ":42:1: incomplete: 40 of the 100 rows of shard 0/1"), std::string::npos) << r.err;
  // Rows after the last checksum (written, not yet summed), a torn row, NUL or 0xFF bytes and
  // garbage there are what a kill leaves: recomputed, and the result is the uninterrupted run's.
  for (const std::string& tail : {good.csv.substr(at[41], at[45] - at[41]), good.csv.substr(at[41], 30), std::string(50, '\0'),
                                 std::string(20, '\xff'), std::string("garbage;row\n")}) {
    write_set(partial, {cut.csv + tail, cut.meta, cut.sums + "0123"});
    r = tillsim("sweep " + sweep_file("table1-grid.yaml") + " --resume -q --out " + out.string());
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("(40 resumed)"), std::string::npos) << r.out;
    EXPECT_EQ(set_of(out), good);
    EXPECT_FALSE(any_of_set_exists(partial));
    fs::remove(out);
  }
}

TEST(SweepFiles, AKillAtAnyByteLeavesFilesThatResumeToTheSameBytes) {
  // The states a SIGKILL can leave, made by cutting a finished run's files: rows are appended to
  // the CSV and then their checksums, so the CSV is cut anywhere and the checksums at most at its
  // complete lines (a torn checksum line too); then the states of a cut finish.
  // Fields too narrow to work (W = 7.1…14.1 m < 2l + b = 14.7 m): skipped rows cost next to
  // nothing to recompute, so the many resumes stay quick under the sanitizers.
  const std::string sw = write_sweep("cuts.yaml", "axes:\n  ratio: [2]\n  area_m2: [100, 200, 300, 400]\n");
  const fs::path ref = scratch() / "cref.csv", out = scratch() / "cout.csv";
  ASSERT_EQ(tillsim("sweep " + sw + " -q --out " + ref.string()).rc, 0);
  const Set good = set_of(ref);
  const auto at = line_starts(good.csv);
  ASSERT_EQ(at.size(), 6u);  // header, 4 rows, the end
  const fs::path partial = out.string() + ".partial";
  auto resume_gives_the_same = [&](const std::string& state) {
    const auto r = tillsim("sweep " + sw + " --resume -q --out " + out.string());
    EXPECT_EQ(r.rc, 0) << state << "\n" << r.err;
    EXPECT_EQ(set_of(out), good) << state;
    EXPECT_FALSE(any_of_set_exists(partial)) << state;
    for (const auto& p : {out, fs::path(out.string() + ".meta.json"), fs::path(out.string() + ".sums")}) fs::remove(p);
  };
  // The CSV cut at a line's start, inside it and before its newline; the checksums at none, half
  // or all of the complete lines, the last of them also with a torn checksum line after it.
  std::set<std::pair<std::size_t, std::size_t>> states;
  for (std::size_t line = 0; line + 1 < at.size(); ++line) {
    for (const std::size_t cut : {at[line], (at[line] + at[line + 1]) / 2, at[line + 1] - 1}) {
      const std::size_t complete = line;  // lines wholly in csv[0, cut)
      for (const std::size_t sums : {std::size_t{0}, complete / 2 * 17, complete * 17, complete * 17 + 9}) {
        if (!states.emplace(cut, sums).second) continue;
        write_set(partial, {good.csv.substr(0, cut), good.meta, good.sums.substr(0, sums)});
        resume_gives_the_same(fmt::format("CSV {} bytes, checksums {} bytes", cut, sums));
      }
    }
  }
  // Everything written, killed before the finish or during it: sidecars moved (one or both)
  // but the CSV not yet renamed; an old target of another run removed or not yet.
  write_set(partial, good);
  resume_gives_the_same("complete, not finished");
  std::ofstream(partial, std::ios::binary) << good.csv;
  std::ofstream(out.string() + ".sums", std::ios::binary) << good.sums;
  std::ofstream(out.string() + ".meta.json", std::ios::binary) << good.meta;
  resume_gives_the_same("both sidecars moved");
  write_set(partial, good);
  fs::rename(partial.string() + ".sums", out.string() + ".sums");
  resume_gives_the_same("the checksums moved");
  write_set(partial, {good.csv.substr(0, at[3]), good.meta, good.sums.substr(0, 3 * 17)});
  write_set(out, set_of(scratch() / "cref.csv"));  // an old finished target beside the partial
  std::ofstream(out, std::ios::binary) << "old\n";
  const auto r = tillsim("sweep " + sw + " --resume -q --out " + out.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(set_of(out), good);
  // Killed at the start: the meta written, no CSV yet.
  std::ofstream(partial.string() + ".meta.json", std::ios::binary) << good.meta;
  fs::remove(out);
  resume_gives_the_same("only the meta of a new partial");
  EXPECT_EQ(states.size(), 51u);  // 15 cuts × 4 checksum lengths, by hand less those that coincide for the first lines
}

TEST(SweepFiles, TheCsvReadsWithPythonsCsvModuleAndNoOptions) {
  // What pandas.read_csv and DuckDB need: one header line, the same number of fields on every
  // line, quoting as RFC 4180 (Table 1's skipped rows give reasons with ≥ and ·).
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const fs::path csv = scratch() / "py.csv";
  ASSERT_EQ(tillsim("sweep " + sweep_file("table1-grid.yaml") + " -q --out " + csv.string()).rc, 0);
  const std::string script = scratch() / "read.py";
  std::ofstream(script) << "import csv, sys\n"
                           "rows = list(csv.reader(open(sys.argv[1], newline='', encoding='utf-8')))\n"
                           "h = rows[0]\n"
                           "assert h[0] == 'point', h\n"
                           "assert all(len(r) == len(h) for r in rows), sorted(set(len(r) for r in rows))\n"
                           "ok = [r for r in rows[1:] if r[h.index('status')] == 'ok']\n"
                           "hours = sum(float(r[h.index('total_h')]) for r in ok)\n"
                           "print(len(rows) - 1, len(ok), len(h), h.index('total_h'), h.index('h_per_ha'), hours > 0)\n"
                           "try:\n"
                           "    import pandas\n"
                           "    d = pandas.read_csv(sys.argv[1])\n"
                           "    print('pandas', d.shape[0], d.shape[1])\n"
                           "except ImportError:\n"
                           "    pass\n";
  const auto r = shell("/usr/bin/python3 " + script + " " + csv.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  // 100 fields, 93 worked (7 skipped: W < 2l + b), 27 columns (the meta's list), hours at 9 and 10.
  EXPECT_EQ(r.out.substr(0, r.out.find('\n') + 1), "100 93 27 9 10 True\n");
  if (r.out.find("pandas") != std::string::npos) {
    EXPECT_NE(r.out.find("pandas 100 27\n"), std::string::npos) << r.out;
  }
}

TEST(SweepFiles, AnAreaInHectaresIsTheSameFieldAsInSquareMetres) {
  const std::string ha = write_sweep("ha.yaml", "axes:\n  ratio: [4]\n  area_ha: [0.5, 1]\n");
  const std::string m2 = write_sweep("m2.yaml", "axes:\n  ratio: [4]\n  area_m2: [5000, 10000]\n");
  const fs::path a = scratch() / "ha.csv", b = scratch() / "m2.csv";
  ASSERT_EQ(tillsim("sweep " + ha + " -q --out " + a.string()).rc, 0);
  ASSERT_EQ(tillsim("sweep " + m2 + " -q --out " + b.string()).rc, 0);
  const auto x = lines_of(slurp(a)), y = lines_of(slurp(b));
  ASSERT_EQ(x.size(), 3u);
  ASSERT_EQ(y.size(), 3u);
  EXPECT_EQ(x[0], replaced(y[0], "area_m2", "area_ha"));
  for (std::size_t i = 1; i < 3; ++i) {
    auto cx = split(x[i]), cy = split(y[i]);
    cx.erase(cx.begin() + 2), cy.erase(cy.begin() + 2);  // the area as written
    EXPECT_EQ(cx, cy);
  }
  // 1 ha at L/W 4: W = √(10⁴ / 4) = 50 m, L = 200 m (by hand).
  EXPECT_EQ(x[2].rfind("1,4,1,50,200,ok,", 0), 0u) << x[2];
  expect_sweep_errors("both.yaml",
                      "schema_version: 1\naxes:\n  area_m2: [5000]\n  ratio: [2]\n  area_ha: [0.5, 20000]\n  tractor.name: [" +
                          std::string(201, 'x') + "]\n",
                      {"@:5:3: axes.area_ha: the area is given once, in m² or in ha (also area_m2 at line 3)",
                       "@:5:18: axes.area_ha: must be a finite number > 0 and ≤ 10000 (got 20000)",
                       "@:6:18: axes.tractor.name: must be at most 200 bytes (got 201)"});
}

/// Runs tillsim on a pseudo-terminal `cols` wide (0: none set, so COLUMNS is read) with stdout
/// to /dev/null; returns what it drew on the terminal and how long it ran.
std::pair<std::string, double> on_terminal(const std::vector<std::string>& args, unsigned short cols, const char* columns_env,
                                           double stop_after_s) {
  std::vector<std::string> all{TILLSIM_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  winsize ws{};
  ws.ws_col = cols;
  ws.ws_row = cols ? 24 : 0;
  int master = -1;
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, &ws);
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    if (columns_env) ::setenv("COLUMNS", columns_env, 1); else ::unsetenv("COLUMNS");
    ::execv(TILLSIM_EXE, argv.data());
    ::_exit(127);
  }
  std::string drawn;
  char buf[4096];
  bool stopped = false;
  while (true) {
    // Polled, so that a run to stop gets its SIGINT on time.
    pollfd p{master, POLLIN, 0};
    const int ready = ::poll(&p, 1, 50);
    if (!stopped && stop_after_s > 0 && std::chrono::steady_clock::now() - t0 > std::chrono::duration<double>(stop_after_s))
      stopped = ::kill(pid, SIGINT) == 0;
    if (ready <= 0) continue;
    const ssize_t n = ::read(master, buf, sizeof buf);
    if (n > 0) drawn.append(buf, static_cast<std::size_t>(n));
    else if (!(n < 0 && errno == EINTR)) break;  // EIO: the child has gone
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(master);
  return {drawn, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

TEST(SweepFiles, TheProgressBarFitsTheTerminalAndRedrawsAtMostFiveTimesASecond) {
  // Reproduced: a 74-column bar wrapped on a 50-column terminal, and was redrawn ten times a
  // second. The long sweep is stopped (SIGINT) after 2 s whatever the build's speed: ten redraws
  // a second would break the limit then; the short ones check the other widths and the last state.
  const std::string big = write_sweep("bar.yaml", "set: {plan.peripheral: best}\naxes:\n  ratio: {from: 1, to: 10, count: 1000}\n"
                                                  "  area_m2: {from: 2000, to: 10000, count: 100}\n");
  const std::string small = write_sweep("bar2.yaml", "axes:\n  ratio: {from: 1, to: 10, count: 40}\n  area_m2: [5000]\n");
  const std::tuple<const std::string*, int, const char*, int, const char*> cases[] = {
      {&big, 50, nullptr, 50, nullptr}, {&small, 0, "40", 40, "40/40 points"}, {&small, 0, nullptr, 80, "40/40 points"}};
  for (const auto& [sw, cols, env, width, last] : cases) {
    const fs::path out = scratch() / fmt::format("bar{}.csv", width);
    const auto [drawn, seconds] =
        on_terminal({"sweep", *sw, "-j", "2", "--out", out.string()}, static_cast<unsigned short>(cols), env, last ? 0.0 : 2.0);
    // What SIGINT makes it say after the bar is not the bar.
    const std::string bar = drawn.substr(0, drawn.find("tillsim sweep: interrupted"));
    // The terminal turns each "\n" into "\r\n": a "\r" before a "\n" ends a line, not a redraw.
    int redraws = 0;
    std::size_t longest = 0;
    std::string seg;
    for (std::size_t i = 0; i < bar.size(); ++i) {
      const char c = bar[i];
      if (c == '\r' || c == '\n') {
        longest = std::max(longest, seg.size()), seg.clear();
        redraws += c == '\r' && (i + 1 == bar.size() || bar[i + 1] != '\n');
      } else {
        seg += c;
      }
    }
    EXPECT_GE(redraws, 1) << drawn;
    EXPECT_LE(redraws, 5 * seconds + 2) << redraws << " redraws in " << seconds << " s";
    if (last) {
      EXPECT_TRUE(fs::exists(out)) << drawn;
      EXPECT_NE(drawn.find(last), std::string::npos) << drawn;  // the last state is drawn
    }
    EXPECT_LE(longest, static_cast<std::size_t>(width - 1)) << width << ": " << drawn;  // never the last column: no wrap
  }
}

}  // namespace
