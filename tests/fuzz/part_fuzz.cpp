// Harness: sweep part files as `tillsim sweep --resume` and `tillsim merge` read them back.
//
// The input: the meta.json, the CSV and the checksums, separated by form feed lines ("\f\n").
// Without a third section the harness writes the checksums the CSV's lines should have, so that
// mutated rows get past them to the row checks. A whole part that checks out complete is merged,
// as `tillsim merge` does, and the merged file set must check out in turn.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "fuzz_support.hpp"
#include "tillsim/sweep/part_files.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tillsim;

/// The input's sections, at most three.
std::vector<std::string_view> sections_of(std::string_view rest) {
  std::vector<std::string_view> out;
  for (std::size_t cut; out.size() < 2 && (cut = rest.find("\f\n")) != std::string_view::npos;) {
    out.push_back(rest.substr(0, cut));
    rest.remove_prefix(cut + 2);
  }
  out.push_back(rest);
  return out;
}

/// The checksum file a writer would give `csv`: one line per line (a torn last line gets none).
std::string sums_of(const sweep::Meta& meta, std::string_view csv) {
  std::string sums;
  std::uint64_t number = 1;
  for (std::size_t at = 0, end; (end = csv.find('\n', at)) != std::string_view::npos; at = end + 1)
    sums += sweep::line_sum(meta, number++, csv.substr(at, end + 1 - at));
  return sums;
}

void write(const fs::path& p, std::string_view text) {
  std::FILE* f = std::fopen(p.c_str(), "wb");
  fuzz::require(f && std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fclose(f) == 0,
                "cannot write the harness's temporary part");
}

/// What was verified is whole lines of `csv`, as many as counted, no more rows than the shard's.
void check_verified(const sweep::Meta& meta, std::string_view csv, const sweep::Verified& v) {
  fuzz::require(v.csv_bytes <= csv.size() && v.rows() <= meta.rows(), "verified past the part's end or its rows");
  fuzz::require(v.csv_bytes == 0 || csv[v.csv_bytes - 1] == '\n', "verified up to the middle of a line");
  std::uint64_t lines = 0;
  for (std::size_t at = 0; at < v.csv_bytes; at = csv.find('\n', at) + 1) ++lines;
  fuzz::require(lines == v.lines, "verified lines and bytes disagree");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > fuzz::kMaxInputBytes) return 0;
  const auto sections = sections_of(fuzz::text_of(data, size));
  fuzz::expect_documented_errors([&] {
    const sweep::MetaFile mf = sweep::parse_meta("fuzz.csv.meta.json", std::string(sections[0]));
    const sweep::Meta& meta = mf.meta;
    const std::string_view csv = sections.size() > 1 ? sections[1] : std::string_view();
    const std::string sums = sections.size() > 2 ? std::string(sections[2]) : sums_of(meta, csv);
    fuzz::expect_documented_errors([&] { check_verified(meta, csv, sweep::verify_texts("fuzz.csv", meta, csv, sums, false)); });
    const sweep::Verified whole = sweep::verify_texts("fuzz.csv", meta, csv, sums, true);
    check_verified(meta, csv, whole);
    fuzz::require(whole.rows() == meta.rows() && whole.csv_bytes == csv.size(), "a complete part that is not whole");
    if (!meta.shard.whole()) return;
    // Merge reads files: one whole part, merged into the file set an unsharded run writes.
    const fs::path dir = fs::temp_directory_path() / ("tillsim-fuzz-part-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const sweep::Files part(dir / "part.csv"), out(dir / "merged.csv");
    write(part.csv, csv), write(part.meta, sweep::meta_json(meta)), write(part.sums, sums);
    sweep::merge({part.csv.string()}, out.csv);
    sweep::verify_complete(out, sweep::read_meta(out.meta.string()).meta);
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  });
  return 0;
}

