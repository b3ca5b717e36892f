// A chart of a table's columns: the columns found by name, the rows filtered, one line per y
// column and group, drawn by the SVG chart.
#include "tillsim/report/table_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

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

std::size_t column(const TextTable& t, const std::string& name, const char* option) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  if (it != t.columns.end()) return static_cast<std::size_t>(it - t.columns.begin());
  std::string all;
  for (const auto& c : t.columns) all += (all.empty() ? "" : ", ") + c;
  throw core::UsageError(fmt::format("{} {}: {} has no column '{}' (its columns: {})", option, name, t.file, name, all));
}

}  // namespace

TextTable read_text_table(const std::string& path) {
  const std::string text = core::read_input_file(path);
  TextTable t;
  t.file = path;
  // The header is the first line that is neither blank nor a comment; its names hold no commas.
  std::size_t at = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
  std::string header;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    std::string line = text.substr(at, end - at);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    at = end + 1;
    if (line.empty() || line.front() == '#') continue;
    header = line;
    break;
  }
  std::size_t from = 0;
  while (!header.empty()) {
    const std::size_t comma = std::min(header.find(',', from), header.size());
    t.columns.push_back(header.substr(from, comma - from));
    if (comma == header.size()) break;
    from = comma + 1;
  }
  std::vector<core::Diagnostic> errors;
  const core::CsvTable csv = core::read_csv(text, header, t.columns.size(), path, errors);
  if (!errors.empty()) throw core::InputError(std::move(errors));
  for (const auto& row : csv.rows) {
    std::vector<std::string> cells;
    for (const auto& f : row.fields) cells.push_back(f.text);
    t.rows.emplace_back(row.line, std::move(cells));
  }
  return t;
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
  RowFilter(const TextTable& t, const std::vector<std::pair<std::string, std::string>>& where)
      : status_(std::find(t.columns.begin(), t.columns.end(), "status") - t.columns.begin()), has_status_(status_ < t.columns.size()) {
    for (const auto& [c, v] : where) where_.emplace_back(column(t, c, "--where"), v);
  }
  [[nodiscard]] bool keeps(const std::vector<std::string>& cells) const {
    if (has_status_ && cells[status_] != "ok") return false;
    return std::none_of(where_.begin(), where_.end(), [&](const auto& w) { return cells[w.first] != w.second; });
  }
  [[nodiscard]] bool filters() const { return !where_.empty(); }

 private:
  std::size_t status_;
  bool has_status_;
  std::vector<std::pair<std::size_t, std::string>> where_;
};

std::string file_name(const TextTable& t) { return std::filesystem::path(t.file).filename().string(); }
}  // namespace

Plot table_plot(const TextTable& t, const TablePlotSpec& spec) {
  const std::size_t x = column(t, spec.x, "--x");
  std::vector<std::size_t> ys;
  for (const auto& y : spec.y) ys.push_back(column(t, y, "--y"));
  const bool by = !spec.by.empty();
  const std::size_t by_column = by ? column(t, spec.by, "--by") : 0;
  const RowFilter filter(t, spec.where);

  // Groups in the order they first appear; within each, one line per y column.
  std::vector<std::string> groups;
  std::map<std::pair<std::string, std::size_t>, std::vector<std::pair<double, double>>> lines;
  std::size_t drawn = 0;
  for (const auto& [line, cells] : t.rows) {
    if (!filter.keeps(cells)) continue;
    const auto xv = core::parse_number<double>(cells[x]);
    if (!xv || !std::isfinite(*xv)) continue;
    const std::string g = by ? cells[by_column] : std::string();
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
    for (std::size_t k = 0; k < ys.size(); ++k)
      if (const auto yv = core::parse_number<double>(cells[ys[k]]); yv && std::isfinite(*yv)) {
        lines[{g, k}].emplace_back(*xv, *yv);
        ++drawn;
      }
  }
  if (drawn == 0)
    throw core::UsageError(fmt::format("{}: no row has numbers in {} and {}{}", t.file, spec.x, spec.y.front(),
                                       filter.filters() ? " where asked" : ""));

  Plot p;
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
  for (const auto& g : groups)
    for (std::size_t k = 0; k < ys.size(); ++k) {
      auto it = lines.find({g, k});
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

Heatmap table_heatmap(const TextTable& t, const TableHeatmapSpec& spec) {
  const std::size_t x = column(t, spec.x, "--x"), y = column(t, spec.y, "--y"), z = column(t, spec.z, "--z");
  const RowFilter filter(t, spec.where);
  struct Cell {
    double x, y, z;
    int line;
  };
  std::vector<Cell> cells;
  for (const auto& [line, row] : t.rows) {
    if (!filter.keeps(row)) continue;
    const auto xv = core::parse_number<double>(row[x]), yv = core::parse_number<double>(row[y]);
    if (!xv || !yv || !std::isfinite(*xv) || !std::isfinite(*yv)) continue;
    const auto zv = core::parse_number<double>(row[z]);
    cells.push_back({*xv, *yv, zv && std::isfinite(*zv) ? *zv : std::numeric_limits<double>::quiet_NaN(), line});
  }
  if (cells.empty())
    throw core::UsageError(fmt::format("{}: no row has numbers in {} and {}{}", t.file, spec.x, spec.y, filter.filters() ? " where asked" : ""));
  Heatmap m;
  for (const auto& c : cells) m.xs.push_back(c.x), m.ys.push_back(c.y);
  for (auto* v : {&m.xs, &m.ys}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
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
