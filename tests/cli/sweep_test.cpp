// `tillsim sweep` and `tillsim merge` end to end: thread counts, shards, kills and resumes give the
// same bytes; skipped points; rows against `tillsim run`; every error of a sweep file at once.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>

#include <chrono>
#include <random>
#include <thread>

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

TEST(Sweep, ThreadCountsGiveTheSameBytes) {
  const fs::path a = scratch() / "j1.csv", b = scratch() / "j2.csv";
  ASSERT_EQ(tillsim("sweep " + sweep_file("table1-grid.yaml") + " -j 1 --out " + a.string()).rc, 0);
  const auto r = tillsim("sweep " + sweep_file("table1-grid.yaml") + " -j 2 --out " + b.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");  // no progress bar when stderr is not a terminal
  EXPECT_EQ(slurp(a), slurp(b));
  const auto rows = lines_of(slurp(a));
  ASSERT_EQ(rows.size(), 102u);  // id line, header, 100 points
  EXPECT_EQ(rows[0].rfind("# tillsim sweep id=", 0), 0u);
  EXPECT_EQ(rows[1].rfind("point,ratio,area_m2,width_m,length_m,status,reason,method,total_s,", 0), 0u) << rows[1];
}

TEST(Sweep, SkippedPointsAreRowsWithTheirReason) {
  // Table 1's blank cells: W = √(A/ratio) < 2l + b = 14.7 m, 7 of the 100 fields (plowing-model.md §9).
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
  EXPECT_EQ(slurp(merged), slurp(whole));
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
  EXPECT_EQ(slurp(merged), slurp(whole));  // the failed merges left the file alone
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
    if (WIFEXITED(status)) EXPECT_TRUE(WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 130) << WEXITSTATUS(status);
    interrupted += WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 130);
  }
  if (!fs::exists(out)) ASSERT_EQ(tillsim("sweep " + sw + " --out " + out.string() + " --resume -q").rc, 0);
  EXPECT_GT(kills, 0);
  EXPECT_GT(interrupted, 0);  // at least one run really was cut short
  EXPECT_EQ(slurp(out), slurp(ref));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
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
  EXPECT_EQ(r.rc, 3);  // not a sweep file: named, line 1
  EXPECT_NE(r.err.find("p.csv.partial:1:1: not a tillsim sweep file"), std::string::npos) << r.err;
}

TEST(Sweep, EveryRowsTotalIsWhatTillsimRunGives) {
  const fs::path a = scratch() / "rows.csv";
  ASSERT_EQ(tillsim("sweep " + sweep_file("table1-grid.yaml") + " --out " + a.string()).rc, 0);
  const auto rows = lines_of(slurp(a));
  const auto header = split(rows[1]);
  const auto col = [&](const char* name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
  int compared = 0;
  for (std::size_t i = 2; i < rows.size(); i += 9) {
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
                       "@:5:24: axes.ratio.to: must be ≥ from = 3 (got 1)", "@:6:19: axes.area_m2: must be a finite number > 0 (got -5)",
                       "@:7:3: axes.field.width_m: cannot be varied with ratio or area_m2, which set it",
                       "@:8:3: axes.plan.turn_policy: a range needs a number key; list the values instead",
                       "@:9:19: outputs: unknown group 'speed'", "@:10:1: unknown key 'extra'",
                       (scratch() / "no/such.yaml: cannot open").string()});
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
  // A kill while the header is written leaves a prefix of it; --resume starts afresh. A name
  // holding " shard=" is free text, not the shard field.
  const std::string file = (scratch() / "n.yaml").string();
  std::ofstream(file) << "schema_version: 1\nname: grid shard=1/2 points=7\nscenario: " << scenario_path("paper/default.yaml")
                      << "\naxes:\n  area_m2: [4000, 5000, 6000]\n";
  const fs::path ref = scratch() / "nref.csv", out = scratch() / "ncut.csv";
  ASSERT_EQ(tillsim("sweep " + file + " --out " + ref.string()).rc, 0);
  const std::string whole = slurp(ref);
  std::ofstream(out.string() + ".partial") << whole.substr(0, 25);  // inside the id line
  const auto r = tillsim("sweep " + file + " --out " + out.string() + " --resume");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(slurp(out), whole);
  // The result reads back (merge of one whole file is itself).
  const fs::path merged = scratch() / "nmerged.csv";
  ASSERT_EQ(tillsim("merge " + out.string() + " --out " + merged.string()).rc, 0);
  EXPECT_EQ(slurp(merged), whole);
}

}  // namespace
