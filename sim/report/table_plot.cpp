// A chart of a table's columns: the columns found by name, the rows filtered, one line per y
// column and group, drawn by the SVG chart.
#include "tillsim/report/table_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "tillsim/core/csv.hpp"
#include "tillsim/core/diagnostic.hpp"
#include "tillsim/core/io.hpp"
#include "tillsim/core/parse.hpp"

namespace tillsim::report {

namespace {

/// Colour-blind-safe (Okabe and Ito), then black.
constexpr std::array<const char*, 8> kPalette{"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                              "#E69F00", "#56B4E9", "#000000", "#F0E442"};

/// The columns named `name` (indices).
std::vector<std::size_t> named(const TextTable& t, const std::string& name) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i] == name) out.push_back(i);
  return out;
}

/// The header's refusal of a name two columns share, which `what` names.
[[noreturn]] void refuse_twice_named(const TextTable& t, const std::vector<std::size_t>& at, const std::string& name,
                                     std::string_view what) {
  throw core::InputError({{t.file, t.header_line, t.header_cols[at[1]],
                           fmt::format("columns {} and {} are both named '{}', which {} names: rename one", at[0] + 1, at[1] + 1,
                                       name, what)}});
}

/// The column `name` that `option` asks for: a usage error when the table has none, an input error
/// (at the header) when it has two.
std::size_t column(const TextTable& t, const std::string& name, const char* option) {
  const auto at = named(t, name);
  if (at.size() > 1) refuse_twice_named(t, at, name, option);
  if (at.size() == 1) return at.front();
  std::string all;
  for (const auto& c : t.columns) all += (all.empty() ? "" : ", ") + c;
  throw core::UsageError(fmt::format("{} {}: {} has no column '{}' (its columns: {})", option, name, t.file, name, all));
}

/// Warnings of the names two columns share that the chart does not read (`used`): nothing of
/// them is drawn, but the user may have meant one of them.
void warn_unread_twice_named(const TextTable& t, const std::vector<std::string>& used, std::vector<std::string>& warnings) {
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    const auto at = named(t, t.columns[i]);
    if (at.size() < 2 || at.front() != i || std::find(used.begin(), used.end(), t.columns[i]) != used.end()) continue;
    warnings.push_back(fmt::format("{}:{}:{}: columns {} and {} are both named '{}' (neither is drawn)", t.file, t.header_line,
                                   t.header_cols[at[1]], at[0] + 1, at[1] + 1, t.columns[i]));
  }
}

/// A column's cells that are not numbers: how many rows, and the first one's line.
struct NotNumbers {
  std::size_t rows = 0;
  int first_line = 0;
  void count(int line) {
    if (rows++ == 0) first_line = line;
  }
};

/// A cell's number: none when it is empty (a failed point's total, left out silently); NaN, counted,
/// when it holds anything but a finite number.
std::optional<double> number_of(std::string_view cell, int line, NotNumbers& bad) {
  if (cell.empty()) return std::nullopt;
  const auto v = core::parse_number<double>(cell);
  if (v && std::isfinite(*v)) return *v;
  bad.count(line);
  return std::numeric_limits<double>::quiet_NaN();
}

/// "2 rows whose x is not a number are left out (the first at line 3)" (`done`: "are left out").
std::string not_numbers_warning(const TextTable& t, const std::string& column, const NotNumbers& bad, std::string_view done_one,
                                std::string_view done_many) {
  return bad.rows == 1 ? fmt::format("{}: 1 row whose {} is not a number {} (line {})", t.file, column, done_one, bad.first_line)
                       : fmt::format("{}: {} rows whose {} is not a number {} (the first at line {})", t.file, bad.rows, column,
                                     done_many, bad.first_line);
}

std::string rows_text(std::size_t n, const char* one, const char* many) { return fmt::format("{} {}", n, n == 1 ? one : many); }

}  // namespace

std::string_view TextTable::cell(std::size_t row, std::size_t column) const {
  const std::size_t k = row * width + slot[column];
  const std::size_t begin = k == 0 ? 0 : ends[k - 1];
  return std::string_view(text).substr(begin, ends[k] - begin);
}

TextTable read_text_table(const std::string& path, const std::vector<std::string>& read, const TableLimits& limits) {
  static_assert(kMaxTableBytes < (std::size_t{1} << 32), "a cell's end is kept in 32 bits");
  const std::string text = core::read_input_file(path, kMaxTableBytes);
  TextTable t;
  t.file = path;
  // The header is the first line that is neither blank nor a comment. Its names as a spreadsheet
  // may write them, quoted ("y ""2""" is y "2"); a quoted line break or text after a closing
  // quote is left to core::read_csv, which reports it. Byte columns count after a BOM on line 1,
  // at a quoted name's opening quote, as core::read_csv counts them.
  const std::size_t bom = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
  std::size_t at = bom;
  for (int line = 1; at < text.size(); ++line) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    std::string_view l = std::string_view(text).substr(at, end - at);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    at = end + 1;
    if (l.empty() || l.front() == '#') continue;
    t.header_line = line;
    for (std::size_t i = 0;; ++i) {  // i: at a name's first byte
      t.header_cols.push_back(1 + static_cast<int>(i));
      std::string name;
      if (i < l.size() && l[i] == '"') {
        for (++i; i < l.size(); ++i) {
          if (l[i] == '"' && !(i + 1 < l.size() && l[i + 1] == '"')) break;
          if (l[i] == '"') ++i;  // a doubled quote is one
          name += l[i];
        }
        while (i < l.size() && l[i] != ',') ++i;
      } else {
        for (; i < l.size() && l[i] != ','; ++i) name += l[i];
      }
      t.columns.push_back(std::move(name));
      if (i >= l.size()) break;
    }
    break;
  }
  // The header read_csv checks: the names joined by commas, which none may hold.
  std::string header;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (t.columns[i].find(',') != std::string::npos)
      throw core::InputError({{path, t.header_line, t.header_cols[i],
                               fmt::format("column {}'s name '{}' holds a comma: rename it (a chart names its columns by "
                                           "their names)",
                                           i + 1, t.columns[i])}});
    header += (i == 0 ? "" : ",") + t.columns[i];
  }
  std::vector<bool> keep(t.columns.size());
  t.slot.assign(t.columns.size(), TextTable::kNotRead);
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    keep[i] = read.empty() || std::find(read.begin(), read.end(), t.columns[i]) != read.end();
    if (keep[i]) t.slot[i] = t.width++;
  }
  // The rows a chart reads are bounded both as rows and as cells of the columns it reads.
  const std::size_t by_cells = limits.max_cells / std::max<std::size_t>(t.width, 1);
  const std::string why = by_cells < limits.max_rows
                              ? fmt::format("a chart reads at most {} cells of the columns it reads (here {} a row)", limits.max_cells, t.width)
                              : fmt::format("a chart reads at most {} rows", limits.max_rows);
  // Reserved once, so that neither the cells' text nor their ends are copied as they grow: a row
  // has a byte at least for each of its fields (a comma or its end), so rows ≤ bytes / fields + 1.
  t.text.reserve(std::min(text.size(), limits.max_cell_bytes));
  t.ends.reserve(std::min(limits.max_cells, (text.size() / std::max<std::size_t>(t.columns.size(), 1) + 1) * t.width));
  std::vector<core::Diagnostic> errors;
  (void)core::read_csv_rows(text, header, t.columns.size(), path, errors, {std::min(limits.max_rows, by_cells), why}, keep,
                            [&](core::CsvRow&& row) {
                              std::size_t bytes = t.text.size();
                              for (const auto& f : row.fields) bytes += f.text.size();
                              if (bytes > limits.max_cell_bytes) {
                                errors.push_back({path, row.line, 1,
                                                  fmt::format("the columns a chart reads hold more than {} of text by this row: a "
                                                              "chart reads at most that",
                                                              core::bytes_shown(limits.max_cell_bytes))});
                                return false;
                              }
                              for (const auto& f : row.fields) {
                                t.text += f.text;
                                t.ends.push_back(static_cast<std::uint32_t>(t.text.size()));
                              }
                              t.lines.push_back(row.line);
                              return true;
                            });
  if (!errors.empty()) throw core::InputError(std::move(errors));
  return t;
}

std::vector<std::string> columns_read(const TablePlotSpec& spec) {
  std::vector<std::string> out{spec.x};
  out.insert(out.end(), spec.y.begin(), spec.y.end());
  if (!spec.by.empty()) out.push_back(spec.by);
  for (const auto& w : spec.where) out.push_back(w.first);
  out.emplace_back("status");
  return out;
}

std::vector<std::string> columns_read(const TableHeatmapSpec& spec) {
  std::vector<std::string> out{spec.x, spec.y, spec.z};
  for (const auto& w : spec.where) out.push_back(w.first);
  out.emplace_back("status");
  return out;
}

namespace {
/// The column's name without its unit's suffix, and the unit ("" when it names none).
std::pair<std::string, std::string> name_and_unit(const std::string& column) {
  // Longest suffix first: _m_s before _s, _m2 before _m.
  static const std::array<std::pair<const char*, const char*>, 12> kUnits{{{"_ha_h", "ha/h"},
                                                                          {"_h_per_ha", "h/ha"},
                                                                          {"_m_s", "m/s"},
                                                                          {"_km_h", "km/h"},
                                                                          {"_m2", "m²"},
                                                                          {"_m3", "m³"},
                                                                          {"_deg", "°"},
                                                                          {"_rpm", "rpm"},
                                                                          {"_ha", "ha"},
                                                                          {"_m", "m"},
                                                                          {"_s", "s"},
                                                                          {"_h", "h"}}};
  if (column == "h_per_ha") return {"time per hectare", "h/ha"};
  if (column == "ratio") return {"L/W", ""};  // a sweep's shape axis
  // Words apart: field_efficiency reads "field efficiency".
  auto words = [](std::string name) {
    std::replace(name.begin(), name.end(), '_', ' ');
    return name;
  };
  for (const auto& [suffix, unit] : kUnits)
    if (column.size() > std::char_traits<char>::length(suffix) && column.ends_with(suffix))
      return {words(column.substr(0, column.size() - std::char_traits<char>::length(suffix))), unit};
  return {words(column), ""};
}
}  // namespace

std::string axis_title(const std::string& column) {
  const auto [name, unit] = name_and_unit(column);
  return unit.empty() ? name : fmt::format("{} ({})", name, unit);
}

namespace {
/// The rows to draw: `status` ok where the table has one, and every `where` column holding its value.
class RowFilter {
 public:
  RowFilter(const TextTable& t, const std::vector<std::pair<std::string, std::string>>& where) : t_(t) {
    const auto status = named(t, "status");
    if (status.size() > 1) refuse_twice_named(t, status, "status", "the filter of rows not ok");
    has_status_ = status.size() == 1;
    if (has_status_) status_ = status.front();
    for (const auto& [c, v] : where) where_.emplace_back(column(t, c, "--where"), v);
  }
  [[nodiscard]] bool keeps(std::size_t row) const {
    if (has_status_ && t_.cell(row, status_) != "ok") return false;
    return std::none_of(where_.begin(), where_.end(), [&](const auto& w) { return t_.cell(row, w.first) != w.second; });
  }
  [[nodiscard]] bool filters() const { return !where_.empty(); }

 private:
  const TextTable& t_;
  std::size_t status_ = 0;
  bool has_status_ = false;
  std::vector<std::pair<std::size_t, std::string>> where_;
};

std::string file_name(const TextTable& t) { return std::filesystem::path(t.file).filename().string(); }
}  // namespace

Plot table_plot(const TextTable& t, const TablePlotSpec& spec, std::vector<std::string>& warnings) {
  if (spec.y.empty()) throw core::UsageError("--y: name at least one column");
  const std::size_t x = column(t, spec.x, "--x");
  std::vector<std::size_t> ys;
  for (const auto& y : spec.y) ys.push_back(column(t, y, "--y"));
  const bool by = !spec.by.empty();
  const std::size_t by_column = by ? column(t, spec.by, "--by") : 0;
  const RowFilter filter(t, spec.where);
  warn_unread_twice_named(t, columns_read(spec), warnings);
  if (ys.size() > kMaxChartLines)
    throw core::UsageError(fmt::format("--y: {} columns: a chart draws at most {} lines", ys.size(), kMaxChartLines));

  // Groups in the order they first appear; within each, one line per y column.
  std::vector<std::string> groups;
  std::map<std::string, std::size_t, std::less<>> group_of;
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::pair<double, double>>> lines;
  std::size_t drawn = 0;
  NotNumbers bad_x;
  std::vector<NotNumbers> bad_y(ys.size());
  for (std::size_t row = 0; row < t.rows(); ++row) {
    if (!filter.keeps(row)) continue;
    const int line = t.lines[row];
    const auto xv = number_of(t.cell(row, x), line, bad_x);
    if (!xv || std::isnan(*xv)) continue;
    const std::string_view g = by ? t.cell(row, by_column) : std::string_view();
    auto it = group_of.find(g);
    if (it == group_of.end()) {
      // Refused as soon as the lines would be more than a chart draws, before any more is read.
      if ((groups.size() + 1) * ys.size() > kMaxChartLines)
        throw core::UsageError(fmt::format("--by {}: {} lines ({} --y column{} × its values in {}): a chart draws at most {}; choose "
                                           "some with --where",
                                           spec.by, (groups.size() + 1) * ys.size(), ys.size(), ys.size() == 1 ? "" : "s", spec.by,
                                           kMaxChartLines));
      it = group_of.emplace(std::string(g), groups.size()).first;
      groups.emplace_back(g);
    }
    for (std::size_t k = 0; k < ys.size(); ++k)
      if (const auto yv = number_of(t.cell(row, ys[k]), line, bad_y[k]); yv && !std::isnan(*yv)) {
        lines[{it->second, k}].emplace_back(*xv, *yv);
        ++drawn;
      }
  }
  Plot p;
  if (bad_x.rows > 0) {
    warnings.push_back(not_numbers_warning(t, spec.x, bad_x, "is left out", "are left out"));
    p.notes.push_back(fmt::format("left out: {}, {} not a number", rows_text(bad_x.rows, "row", "rows"), spec.x));
  }
  for (std::size_t k = 0; k < ys.size(); ++k)
    if (bad_y[k].rows > 0) {
      warnings.push_back(not_numbers_warning(t, spec.y[k], bad_y[k], fmt::format("has no point of {}", spec.y[k]),
                                             fmt::format("have no point of {}", spec.y[k])));
      p.notes.push_back(fmt::format("left out: {}, {} not a number", rows_text(bad_y[k].rows, "point", "points"), spec.y[k]));
    }
  if (drawn == 0)
    throw core::UsageError(fmt::format("{}: no row has numbers in {} and {}{}", t.file, spec.x, spec.y.front(),
                                       filter.filters() ? " where asked" : ""));

  std::string ys_named;
  for (const auto& y : spec.y) ys_named += (ys_named.empty() ? "" : ", ") + y;
  p.title = !spec.title.empty() ? spec.title
                                : fmt::format("{}: {} against {}{}", file_name(t), ys_named, spec.x,
                                              by ? fmt::format(" by {}", spec.by) : std::string());
  p.x_label = axis_title(spec.x);
  // Several y columns: their names, and their unit when they share one.
  std::string names, unit = name_and_unit(spec.y.front()).second;
  for (const auto& y : spec.y) {
    const auto [n, u] = name_and_unit(y);
    names += (names.empty() ? "" : ", ") + n;
    if (u != unit) unit.clear();
  }
  p.y_label = unit.empty() ? names : fmt::format("{} ({})", names, unit);
  std::size_t colour = 0;
  for (std::size_t gi = 0; gi < groups.size(); ++gi)
    for (std::size_t k = 0; k < ys.size(); ++k) {
      const std::string& g = groups[gi];
      auto it = lines.find({gi, k});
      if (it == lines.end()) continue;
      auto& pts = it->second;
      std::stable_sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      std::string name = spec.y.size() > 1 ? spec.y[k] : std::string();
      if (by) name += (name.empty() ? "" : ", ") + fmt::format("{} = {}", spec.by, g);
      if (name.empty()) name = spec.y[k];
      p.series.push_back({name, kPalette[colour++ % kPalette.size()], Series::Style::solid_markers, std::move(pts)});
    }
  return p;
}

Heatmap table_heatmap(const TextTable& t, const TableHeatmapSpec& spec, std::vector<std::string>& warnings) {
  const std::size_t x = column(t, spec.x, "--x"), y = column(t, spec.y, "--y"), z = column(t, spec.z, "--z");
  const RowFilter filter(t, spec.where);
  warn_unread_twice_named(t, columns_read(spec), warnings);
  struct Cell {
    double x, y, z;
    int line;
  };
  std::vector<Cell> cells;
  NotNumbers bad_x, bad_y, bad_z;
  for (std::size_t row = 0; row < t.rows(); ++row) {
    if (!filter.keeps(row)) continue;
    const int line = t.lines[row];
    const auto xv = number_of(t.cell(row, x), line, bad_x);
    if (!xv || std::isnan(*xv)) continue;
    const auto yv = number_of(t.cell(row, y), line, bad_y);
    if (!yv || std::isnan(*yv)) continue;
    const auto zv = number_of(t.cell(row, z), line, bad_z);
    cells.push_back({*xv, *yv, zv.value_or(std::numeric_limits<double>::quiet_NaN()), line});
  }
  if (bad_x.rows > 0) warnings.push_back(not_numbers_warning(t, spec.x, bad_x, "is left out", "are left out"));
  if (bad_y.rows > 0) warnings.push_back(not_numbers_warning(t, spec.y, bad_y, "is left out", "are left out"));
  if (bad_z.rows > 0) warnings.push_back(not_numbers_warning(t, spec.z, bad_z, "has an empty cell", "have an empty cell"));
  if (cells.empty())
    throw core::UsageError(fmt::format("{}: no row has numbers in {} and {}{}", t.file, spec.x, spec.y, filter.filters() ? " where asked" : ""));
  Heatmap m;
  for (const auto& c : cells) m.xs.push_back(c.x), m.ys.push_back(c.y);
  for (auto* v : {&m.xs, &m.ys}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  // Refused before the grid is made: a million-point sweep's axes would make 10¹² cells.
  if (static_cast<double>(m.xs.size()) * static_cast<double>(m.ys.size()) > static_cast<double>(kMaxHeatmapCells))
    throw core::UsageError(fmt::format("--heatmap: {} values of {} × {} of {} = {} cells: a heatmap draws at most {}; choose some "
                                       "with --where",
                                       m.xs.size(), spec.x, m.ys.size(), spec.y, m.xs.size() * m.ys.size(), kMaxHeatmapCells));
  m.z.assign(m.xs.size() * m.ys.size(), std::numeric_limits<double>::quiet_NaN());
  std::vector<int> filled_by(m.z.size(), 0);
  for (const auto& c : cells) {
    const auto i = static_cast<std::size_t>(std::lower_bound(m.xs.begin(), m.xs.end(), c.x) - m.xs.begin());
    const auto j = static_cast<std::size_t>(std::lower_bound(m.ys.begin(), m.ys.end(), c.y) - m.ys.begin());
    const std::size_t k = j * m.xs.size() + i;
    if (filled_by[k] != 0)
      throw core::UsageError(fmt::format("{}: lines {} and {} both hold {} = {:g}, {} = {:g}: choose one with --where", t.file,
                                         filled_by[k], c.line, spec.x, c.x, spec.y, c.y));
    filled_by[k] = c.line;
    m.z[k] = c.z;
  }
  m.title = !spec.title.empty() ? spec.title : fmt::format("{}: {} over {} and {}", file_name(t), spec.z, spec.x, spec.y);
  m.x_label = axis_title(spec.x);
  m.y_label = axis_title(spec.y);
  m.z_label = axis_title(spec.z);
  return m;
}

}  // namespace tillsim::report
