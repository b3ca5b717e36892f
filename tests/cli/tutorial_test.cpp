// The README's "Your own field" and docs/tutorial.md, run as a new user would: every `sh` block in
// order in an empty folder (where build/bin/tillsim is the program under test), each must exit 0,
// and every line of the `text` block under it (but `…`) must be in what it printed. The expected
// lines are the docs' own; the docs stay true because this test fails otherwise.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_helpers.hpp"

namespace {

using namespace tillsim_test;

struct Step {
  std::string commands;
  std::vector<std::string> expected;  ///< lines the output holds
  int line = 0;                       ///< of the block in the doc
};

/// The sh blocks of `markdown` (from the heading `section` to the next heading of its level, or all
/// of it when `section` is empty), each with the text block right after it.
std::vector<Step> steps_of(const std::string& markdown, const std::string& section) {
  std::istringstream in(markdown);
  std::vector<Step> steps;
  std::string l;
  int n = 0;
  bool inside = section.empty();
  std::string fence;  // the open block's language, empty outside a block
  std::string body;
  while (std::getline(in, l)) {
    ++n;
    if (!section.empty() && fence.empty() && l.rfind("## ", 0) == 0) inside = l == section;
    if (!inside) continue;
    if (fence.empty() && l.rfind("```", 0) == 0 && l.size() > 3) {
      fence = l.substr(3);
      body.clear();
      if (fence == "sh") steps.push_back({"", {}, n});
      continue;
    }
    if (!fence.empty() && l == "```") {
      if (fence == "text" && !steps.empty() && steps.back().expected.empty()) {
        std::istringstream lines(body);
        for (std::string e; std::getline(lines, e);)
          if (e != "…") steps.back().expected.push_back(e);
      }
      fence.clear();
      continue;
    }
    if (fence == "sh") steps.back().commands += l + "\n";
    if (!fence.empty()) body += l + "\n";
  }
  return steps;
}

void run_steps(const std::string& doc, const std::string& section) {
  const std::string text = slurp(fs::path(TILLSIM_SOURCE_DIR) / doc);
  const auto steps = steps_of(text, section);
  ASSERT_FALSE(steps.empty()) << doc << " " << section;
  const fs::path dir = scratch() / ("steps_" + fs::path(doc).stem().string());
  fs::remove_all(dir);
  fs::create_directories(dir / "build" / "bin");
  fs::create_symlink(TILLSIM_EXE, dir / "build" / "bin" / "tillsim");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const fs::path script = dir / ("step" + std::to_string(i) + ".sh");
    std::ofstream(script) << "set -euo pipefail\n" << steps[i].commands;
    const fs::path out = dir / ("step" + std::to_string(i) + ".out");
    const std::string cmd = "cd '" + dir.string() + "' && bash '" + script.string() + "' >'" + out.string() + "' 2>&1";
    const int status = std::system(cmd.c_str());
    const std::string got = slurp(out);
    ASSERT_EQ(status, 0) << doc << ":" << steps[i].line << ": the step failed:\n" << steps[i].commands << got;
    for (const auto& e : steps[i].expected)
      EXPECT_NE(got.find(e), std::string::npos) << doc << ":" << steps[i].line << ": the output lacks\n  " << e << "\ngot:\n"
                                                << got;
  }
}

TEST(Tutorial, EveryStepRunsAsWritten) { run_steps("docs/tutorial.md", ""); }

TEST(Tutorial, TheReadmesOwnFieldSectionRunsAsWritten) { run_steps("README.md", "## Your own field"); }

}  // namespace
