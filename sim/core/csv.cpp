#include "tillsim/core/csv.hpp"

#include <fmt/format.h>

namespace tillsim::core {

std::vector<CsvRow> read_csv(std::string_view text, std::string_view header, std::size_t fields,
                             const std::string& file_name, std::vector<Diagnostic>& errors) {
  std::vector<CsvRow> rows;
  // A UTF-8 byte-order mark (Excel's "CSV UTF-8") is not part of the header; columns count after it.
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  bool header_seen = false;
  int line_no = 0;
  for (std::size_t pos = 0; pos <= text.size();) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line.front() == '#') continue;
    if (!header_seen) {
      header_seen = true;
      if (line != header) errors.push_back({file_name, line_no, 1, fmt::format("header must be '{}'", header)});
      continue;
    }
    CsvRow row{line_no, {}};
    for (std::size_t start = 0;;) {
      const std::size_t comma = line.find(',', start);
      row.fields.push_back({line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start),
                            static_cast<int>(start) + 1});
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (row.fields.size() != fields) {
      errors.push_back({file_name, line_no, 1,
                        fmt::format("expected {} comma-separated fields ({}), found {}", fields, header, row.fields.size())});
      continue;
    }
    rows.push_back(std::move(row));
  }
  if (!header_seen) errors.push_back({file_name, 0, 0, fmt::format("no header '{}' found", header)});
  return rows;
}

}  // namespace tillsim::core
