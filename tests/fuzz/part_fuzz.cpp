// Harness: sweep part files as `tillsim sweep --resume` and `tillsim merge` read them. The input is
// one part, or several separated by a form feed line ("\f\n"), merged as `tillsim merge` merges them.
#include <vector>

#include "fuzz_support.hpp"
#include "tillsim/sweep/sweep.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tillsim;
  if (size > fuzz::kMaxInputBytes) return 0;
  std::vector<std::string> texts;
  std::string_view rest = fuzz::text_of(data, size);
  for (std::size_t cut; (cut = rest.find("\f\n")) != std::string_view::npos && texts.size() < 7;) {
    texts.emplace_back(rest.substr(0, cut));
    rest.remove_prefix(cut + 2);
  }
  texts.emplace_back(rest);

  std::vector<sweep::Part> parts;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    fuzz::expect_documented_errors([&] {
      sweep::Part p = sweep::parse_part("part-" + std::to_string(i) + ".csv", texts[i]);
      // What resume keeps: the header and the complete rows, each a prefix of the file.
      fuzz::require(p.header_end <= p.text.size() && p.complete_bytes() <= p.text.size(), "a part cut past its end");
      fuzz::require(p.row_ends.size() <= p.shard.size(p.points), "a part with more rows than its shard");
      // A row kept is a whole row: as many columns as the header (what merge copies into the result).
      const std::string_view header = p.header();
      const std::size_t columns = fuzz::csv_fields(header.substr(header.find('\n') + 1));
      for (std::size_t r = 0; r < p.row_ends.size(); ++r) {
        fuzz::require(!p.row(r).empty() && p.row(r).back() == '\n', "a part row without its newline");
        fuzz::require(fuzz::csv_fields(p.row(r)) == columns, "a part row kept with other columns than its header");
      }
      parts.push_back(std::move(p));
    });
  }
  if (parts.empty()) return 0;
  fuzz::expect_documented_errors([&] {
    const std::string merged = sweep::merge(parts);
    // The merged file is the one an unsharded run writes: it reads back whole.
    const sweep::Part whole = sweep::parse_part("merged.csv", merged);
    fuzz::require(whole.shard.whole() && whole.points == parts.front().points &&
                      whole.row_ends.size() == whole.points && whole.id == parts.front().id,
                  "a merged file that does not read back as the whole sweep");
  });
  return 0;
}
