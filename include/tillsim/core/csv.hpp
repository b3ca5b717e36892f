#pragma once
/// Reading CSV data files (Table 1, the appendix measurements, sieve and soil-movement data) the
/// way spreadsheets and pandas write them: RFC 4180, plus '#' comment lines.

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "tillsim/core/diagnostic.hpp"

namespace tillsim::core {

/// One field, unquoted, and where its first byte (the opening quote of a quoted field) stands:
/// 1-based physical line and byte column.
struct CsvField {
  std::string text;
  int line = 0;
  int col = 1;
};

/// One record and the 1-based physical line it starts on.
struct CsvRow {
  int line = 0;
  std::vector<CsvField> fields;
  /// A record between the previous row (or the header) and this one was left out for an error, so
  /// a check against the previous record (order, the first row) would judge the wrong neighbour.
  bool follows_rejected = false;
};

struct CsvTable {
  int header_line = 1;  ///< where a problem of the data as a whole is reported
  std::vector<CsvRow> rows;
};

/// A file kind's limit on its data rows, checked as they are read (before any work on them): the
/// first record beyond `max_rows` is an error, "more than N data rows: `why`", and reading stops,
/// so neither the rows kept nor the errors grow past the limit.
struct CsvRowLimit {
  std::size_t max_rows = std::numeric_limits<std::size_t>::max();
  std::string_view why;
};

/// The records of `text` after its header, read as RFC 4180: fields separated by ',', records
/// ended by LF or CRLF; a field that starts with '"' is quoted, may hold ',', '"' (doubled) and
/// line breaks, and must end at its closing quote (a quote inside an unquoted field is an ordinary
/// character). Also: a leading UTF-8 byte-order mark is dropped (columns count after it); a record
/// that starts on a blank line or with '#' is skipped. The header's fields must be those of
/// `header` (comma-separated, in order). Appended to `errors`, each at its line and column, the
/// record then left out: a wrong header, no header (line 1), no records after it (the header's
/// line), an unterminated quote (where it opens), text after a closing quote, a record of other
/// than `fields` fields, a byte that is not UTF-8 in a field (nothing invalid reaches an output),
/// a record beyond `limit`.
[[nodiscard]] CsvTable read_csv(std::string_view text, std::string_view header, std::size_t fields,
                                const std::string& file_name, std::vector<Diagnostic>& errors, const CsvRowLimit& limit = {});

/// As read_csv, but each row is handed to `row` as it is read rather than kept (a large file's rows
/// are never all held), with only the fields `keep` marks (keep[i] for field i; the others are
/// read, counted and checked for their quotes, neither stored nor checked for UTF-8: nothing of
/// them reaches an output). Reading stops where `row` returns false (it has appended its own
/// error). Returns the header's line (where a problem of the data as a whole is reported).
int read_csv_rows(std::string_view text, std::string_view header, std::size_t fields, const std::string& file_name,
                  std::vector<Diagnostic>& errors, const CsvRowLimit& limit, const std::vector<bool>& keep,
                  const std::function<bool(CsvRow&&)>& row);

/// `message` at the field's position.
[[nodiscard]] Diagnostic at(const std::string& file_name, const CsvField& field, std::string message);

}  // namespace tillsim::core
