#pragma once
/// A chart of a table's columns (a sweep's CSV): one line per y column and per value of a
/// grouping column, axis titles and units read from the column names.

#include <string>
#include <utility>
#include <vector>

#include "tillsim/report/svg_plot.hpp"

namespace tillsim::report {

/// A table as read: its column names and its rows of text, each row with the line it came from.
struct TextTable {
  std::string file;
  std::vector<std::string> columns;
  std::vector<std::pair<int, std::vector<std::string>>> rows;
};

/// Reads a CSV file whose first record names its columns (a sweep's result). Throws
/// core::InputError with every problem at its line and column.
[[nodiscard]] TextTable read_text_table(const std::string& path);

struct TablePlotSpec {
  std::string x;
  std::vector<std::string> y;  ///< one line each
  std::string by;              ///< one line per value of it (and per y column); empty: none
  std::vector<std::pair<std::string, std::string>> where;  ///< rows whose column holds the value
  std::string title;           ///< empty: the file's name and the columns
};

/// The chart. Rows with a `status` column other than "ok" are left out (they have no totals), so
/// are empty cells; a line's points are sorted by x. Throws core::UsageError naming a column the
/// table lacks (and the columns it has), or when no row is left to draw.
[[nodiscard]] Plot table_plot(const TextTable& table, const TablePlotSpec& spec);

struct TableHeatmapSpec {
  std::string x, y, z;
  std::vector<std::pair<std::string, std::string>> where;
  std::string title;  ///< empty: the file's name and the columns
};

/// The grid of z over the values x and y take (a two-axis sweep: L/W × area). Rows filtered as
/// for table_plot; a cell no row fills is left empty. Throws core::UsageError naming a column
/// the table lacks, a cell two rows fill (with their lines: filter them with `where`), or when
/// no row is left.
[[nodiscard]] Heatmap table_heatmap(const TextTable& table, const TableHeatmapSpec& spec);

/// "total (s)" for total_s, "field.skew (°)" for field.skew_deg, "area (m²)" for area_m2: the
/// column's name and the unit its suffix names; the name itself when it names none.
[[nodiscard]] std::string axis_title(const std::string& column);

}  // namespace tillsim::report
