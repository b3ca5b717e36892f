// The fuzzing dictionary (scenario.dict) holds every key of the schema, whole and in its dotted
// parts, and every value a name key allows: the schema itself (scenario::flatten) is the list, so a
// key added to the loader fails this test until the dictionary has it.
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tillsim/scenario/load.hpp"
#include "tillsim/scenario/sweep_def.hpp"

namespace {

using tillsim::scenario::Scenario;

/// The quoted strings of a libFuzzer dictionary: one a line, `name="text"` or `"text"`, with \\,
/// \" and \xNN escapes; '#' lines are comments.
std::set<std::string> dictionary_entries(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::set<std::string> out;
  for (std::string line; std::getline(in, line);) {
    const auto open = line.find('"');
    if (line.empty() || line[0] == '#' || open == std::string::npos) continue;
    std::string text;
    for (std::size_t i = open + 1; i < line.size() && line[i] != '"'; ++i) {
      if (line[i] == '\\' && i + 1 < line.size()) {
        ++i;
        if (line[i] == 'x' && i + 2 < line.size()) {
          text += static_cast<char>(std::stoi(line.substr(i + 1, 2), nullptr, 16));
          i += 2;
          continue;
        }
      }
      text += line[i];
    }
    out.insert(text);
  }
  return out;
}

/// The plow's keys and the rotary tiller's (with the keys it reads only when given), so that
/// flatten lists every key of the schema.
std::vector<std::string> every_key_path() {
  Scenario plow, rotary, shaped;
  for (const auto& [key, value] : {std::pair{"implement.kind", "rotary_tiller"}, std::pair{"implement.pto_rpm", "540"},
                                   std::pair{"implement.gears_m_s", "0.3"}})
    EXPECT_EQ(tillsim::scenario::set_key(rotary, key, value), "") << key;
  // The boundary keys and the driving direction are listed only when given.
  for (const auto& [key, value] : {std::pair{"field.boundary_m", "0 0, 50 0, 50 200, 0 200"}, std::pair{"field.boundary_file", "f.geojson"},
                                   std::pair{"field.boundary_feature", "plot"}, std::pair{"field.crs", "EPSG:32652"},
                                   std::pair{"plan.driving_angle_deg", "90"}})
    EXPECT_EQ(tillsim::scenario::set_key(shaped, key, value), "") << key;
  std::set<std::string> seen;
  std::vector<std::string> out;
  for (const Scenario* s : {&plow, &rotary, &shaped})
    for (const auto& kv : tillsim::scenario::flatten(*s))
      if (seen.insert(kv.key_path).second) out.push_back(kv.key_path);
  return out;
}

/// The values a name key allows, from the loader's own message for a value it refuses:
/// "must be one of a, b, c (got no value)" or "must be a (got no value)"; empty for other keys.
std::vector<std::string> allowed_names(const std::string& key_path) {
  Scenario s;
  const std::string why = tillsim::scenario::set_key(s, key_path, "");
  std::string list;
  for (const char* lead : {"must be one of ", "must be "})
    if (why.rfind(lead, 0) == 0) {
      list = why.substr(std::string(lead).size());
      break;
    }
  list = list.substr(0, list.find(" (got"));
  std::vector<std::string> out;
  for (std::size_t at = 0; !list.empty() && at != std::string::npos;) {
    const auto comma = list.find(", ", at);
    out.push_back(list.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    at = comma == std::string::npos ? comma : comma + 2;
  }
  // A number's rule reads "must be a finite number > 0", a string's is never refused: no names.
  if (!out.empty() && out.front().find(' ') != std::string::npos) return {};
  return out;
}

TEST(FuzzDictionary, HoldsEveryKeyPathAndEachOfItsParts) {
  const auto dict = dictionary_entries(TILLSIM_FUZZ_DICT);
  const auto paths = every_key_path();
  ASSERT_GE(paths.size(), 63u);  // the schema's 63 keys when this test was written (scenario-schema.md)
  for (const auto& path : paths) {
    EXPECT_TRUE(dict.count(path)) << "scenario.dict lacks the key path \"" << path << "\"";
    for (std::size_t from = 0, dot = 0; dot != std::string::npos; from = dot + 1) {
      dot = path.find('.', from);
      const std::string part = path.substr(from, dot == std::string::npos ? dot : dot - from);
      EXPECT_TRUE(dict.count(part)) << "scenario.dict lacks \"" << part << "\" (of " << path << ")";
    }
  }
}

TEST(FuzzDictionary, HoldsEveryValueOfTheNameKeys) {
  const auto dict = dictionary_entries(TILLSIM_FUZZ_DICT);
  std::size_t names = 0;
  for (const auto& path : every_key_path())
    for (const auto& value : allowed_names(path)) {
      ++names;
      EXPECT_TRUE(dict.count(value)) << "scenario.dict lacks \"" << value << "\" (a value of " << path << ")";
    }
  EXPECT_GE(names, 33u);  // 12 keys' 33 values when this test was written (schema_version's "1" among them)
}

TEST(FuzzDictionary, HoldsTheSweepAxesAndOutputGroups) {
  const auto dict = dictionary_entries(TILLSIM_FUZZ_DICT);
  EXPECT_TRUE(dict.count(tillsim::scenario::kRatioAxis));
  EXPECT_TRUE(dict.count(tillsim::scenario::kAreaAxis));
  for (const char* group : tillsim::scenario::kOutputGroups) EXPECT_TRUE(dict.count(group)) << group;
}

TEST(FuzzDictionary, ReadsEscapes) {
  // The reader the tests above rely on, on a dictionary written here: a name, a quote, a byte.
  const std::string path = ::testing::TempDir() + "escapes.dict";
  std::ofstream(path) << "# comment \"not an entry\"\nkw1=\"a.b\"\n\"q\\\"\\\\\"\n\"\\xff\"\n";
  EXPECT_EQ(dictionary_entries(path), (std::set<std::string>{"a.b", "q\"\\", "\xff"}));
}

}  // namespace
