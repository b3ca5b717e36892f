#pragma once
/// A chart of a table's columns (a sweep's CSV): one line per y column and per value of a
/// grouping column, axis titles and units read from the column names.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tillsim/report/svg_plot.hpp"

namespace tillsim::report {

/// The largest CSV a chart reads: a million-point sweep's result is some 290 MB.
inline constexpr std::size_t kMaxTableBytes = std::size_t{512} << 20;

/// What a chart reads of its CSV, each checked as the rows are read (the first row beyond is an
/// error and reading stops there): its data rows, and the cells of the columns it reads (rows ×
/// those columns) and their text, which with the file's bytes bound its memory.
struct TableLimits {
  std::size_t max_rows = 1'000'000;
  std::size_t max_cells = 10'000'000;
  std::size_t max_cell_bytes = std::size_t{128} << 20;
};

/// The most lines a chart draws (--y columns × --by values: as many as its legend holds beside the
/// plot, with its notes; eight colours repeat three times) and the most cells of a heatmap (a
/// 316 × 316 grid, cells of 2 px, drawn to PNG in seconds).
inline constexpr std::size_t kMaxChartLines = 24;
inline constexpr std::size_t kMaxHeatmapCells = 100'000;

/// A table as read: its column names, and the cells of the columns asked for, row by row (held end
/// to end in one string, so a million rows cost their bytes and 4 more a cell).
struct TextTable {
  std::string file;
  int header_line = 1;
  std::vector<std::string> columns;  ///< every name of the header, in order
  std::vector<int> header_cols;      ///< where each name starts on the header's line (byte column)
  static constexpr std::size_t kNotRead = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> slot;     ///< each column's place among a row's cells read, or kNotRead
  std::size_t width = 0;             ///< cells read a row
  std::string text;                  ///< those cells, end to end
  std::vector<std::uint32_t> ends;   ///< where each cell ends in `text`, row by row
  std::vector<int> lines;            ///< each row's line in the file

  [[nodiscard]] std::size_t rows() const { return lines.size(); }
  /// The text of column `column` (one that was read) in row `row`.
  [[nodiscard]] std::string_view cell(std::size_t row, std::size_t column) const;
};

/// Reads a CSV file whose first record names its columns (a sweep's result), keeping the cells of
/// the columns named in `read` (of every column when it is empty). Throws core::InputError with
/// every problem at its line and column: those of core::read_csv (a byte that is not UTF-8 only in
/// a column read), a file over kMaxTableBytes, the row that goes beyond `limits`.
[[nodiscard]] TextTable read_text_table(const std::string& path, const std::vector<std::string>& read = {},
                                        const TableLimits& limits = {});

struct TablePlotSpec {
  std::string x;
  std::vector<std::string> y;  ///< one line each
  std::string by;              ///< one line per value of it (and per y column); empty: none
  std::vector<std::pair<std::string, std::string>> where;  ///< rows whose column holds the value
  std::string title;           ///< empty: the file's name and the columns
};

/// The columns a chart of `spec` reads: x, y, by, those of `where`, and `status`.
[[nodiscard]] std::vector<std::string> columns_read(const TablePlotSpec& spec);

/// The chart. Rows with a `status` column other than "ok" are left out (they have no totals), so
/// are empty cells; a line's points are sorted by x. A cell of x or y that holds anything but a
/// finite number leaves its row (its point) out too, counted in a warning appended to `warnings`
/// and a note on the chart; so is a repeated column name the chart does not read. Throws
/// core::UsageError naming a column the table lacks (and the columns it has), more than
/// kMaxChartLines lines, or when no row is left to draw; core::InputError at the header when a
/// column the chart reads shares its name with another.
[[nodiscard]] Plot table_plot(const TextTable& table, const TablePlotSpec& spec, std::vector<std::string>& warnings);

struct TableHeatmapSpec {
  std::string x, y, z;
  std::vector<std::pair<std::string, std::string>> where;
  std::string title;  ///< empty: the file's name and the columns
};

/// The columns a heatmap of `spec` reads: x, y, z, those of `where`, and `status`.
[[nodiscard]] std::vector<std::string> columns_read(const TableHeatmapSpec& spec);

/// The grid of z over the values x and y take (a two-axis sweep: L/W × area). Rows filtered as
/// for table_plot, with its warnings (a z that is not a number leaves its cell empty, counted); a
/// cell no row fills is left empty. Throws core::UsageError naming a column the table lacks, a
/// cell two rows fill (with their lines: filter them with `where`), a grid of more than
/// kMaxHeatmapCells cells, or when no row is left; core::InputError as table_plot.
[[nodiscard]] Heatmap table_heatmap(const TextTable& table, const TableHeatmapSpec& spec, std::vector<std::string>& warnings);

/// "total (s)" for total_s, "field.skew (°)" for field.skew_deg, "area (m²)" for area_m2: the
/// column's name and the unit its suffix names; the name itself when it names none.
[[nodiscard]] std::string axis_title(const std::string& column);

}  // namespace tillsim::report
