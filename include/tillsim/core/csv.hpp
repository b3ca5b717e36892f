#pragma once
/// Reading the small CSV data files tillsim ships (Table 1, the appendix measurements).

#include <string>
#include <string_view>
#include <vector>

#include "tillsim/core/diagnostic.hpp"

namespace tillsim::core {

/// One comma-separated field (no quoting) and its 1-based column.
struct CsvField {
  std::string_view text;
  int col = 1;
};

/// One data row and its 1-based line number.
struct CsvRow {
  int line = 0;
  std::vector<CsvField> fields;
};

/// The data rows of `text`: a leading UTF-8 byte-order mark dropped, blank and '#' comment lines
/// skipped, '\r' stripped. The first row must
/// be `header` exactly; a wrong or missing header, or a row with other than `fields` fields, is a
/// diagnostic appended to `errors` (the row is then left out). Views point into `text`.
[[nodiscard]] std::vector<CsvRow> read_csv(std::string_view text, std::string_view header, std::size_t fields,
                                           const std::string& file_name, std::vector<Diagnostic>& errors);

}  // namespace tillsim::core
