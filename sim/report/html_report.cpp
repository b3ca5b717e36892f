#include "tillsim/report/html_report.hpp"

#include <algorithm>
#include <array>
#include <initializer_list>
#include <set>
#include <type_traits>
#include <variant>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tillsim/core/version.hpp"
#include "tillsim/report/bar_chart.hpp"
#include "tillsim/report/field_map.hpp"
#include "tillsim/scenario/echo.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::report {
namespace {

using route::OpKind;
const auto esc = markup_escape;


constexpr const char* kStyle = R"(body { font-family: system-ui, "DejaVu Sans", sans-serif; color: #222; background: #fafaf7;
  max-width: 1100px; margin: 0 auto; padding: 16px 24px; line-height: 1.45; }
h1 { font-size: 1.7em; margin: 0.2em 0; }
h2 { font-size: 1.3em; margin-top: 1.6em; border-bottom: 2px solid #5a3d1e; padding-bottom: 2px; }
h3 { font-size: 1.05em; }
p.sub { color: #555; margin-top: 0; }
p.explain { color: #444; max-width: 60em; }
nav a { margin-right: 1em; color: #2c5f8a; }
table { border-collapse: collapse; margin: 0.5em 0 1em; background: white; }
th, td { border: 1px solid #ccc; padding: 3px 8px; }
th { background: #eee8dc; text-align: left; font-weight: 600; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.num .ops { color: #777; font-size: 0.85em; }
tr.chosen td { background: #eef6e4; font-weight: 600; }
.headline { font-size: 1.15em; background: white; border-left: 4px solid #6b8e23; padding: 8px 12px; }
.figure { background: white; border: 1px solid #ccc; padding: 8px; overflow-x: auto; }
.figure svg { max-width: 100%; height: auto; display: block; }
.map svg { max-height: 1100px; width: auto; }
pre { background: white; border: 1px solid #ccc; padding: 8px; overflow-x: auto; white-space: pre-wrap; font-size: 0.85em; }
ul.notes { color: #444; }
.columns { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; }
.columns table { margin: 0; }
footer { color: #777; font-size: 0.85em; margin-top: 2em; }
)";

std::string num(double v, int decimals = 2) { return fmt::format("{:.{}f}", v, decimals); }
std::string td_num(const std::string& text) { return "<td class=\"num\">" + text + "</td>"; }
std::string td(std::string_view text) { return "<td>" + esc(text) + "</td>"; }
std::string heads(std::initializer_list<std::string_view> names) {
  std::string s = "<tr>";
  for (const auto n : names) s += "<th>" + esc(n) + "</th>";
  return s + "</tr>\n";
}
std::string section(std::string_view id, std::string_view heading, std::string_view explain) {
  // Prefixed: the inline map's own ids (its group "map", its clip paths) must stay the only ones of their name.
  return fmt::format("<section id=\"report-{}\">\n<h2>{}</h2>\n<p class=\"explain\">{}</p>\n", id, esc(heading), esc(explain));
}
/// "+1.90 %": the run against a closed form, as the text summary gives it.
std::string rel(double sim_s, double cf_s) { return fmt::format("{:+.2f}", (sim_s / cf_s - 1) * 100); }

/// The operation kinds any method has, in the breakdown's order.
std::vector<int> kinds_used(const run::RunResult& r) {
  std::vector<int> out;
  for (int k = 0; k < route::kOpKinds; ++k) {
    bool used = false;
    for (const auto& m : r.methods) used |= m.count_by_kind[k] > 0;
    if (used) out.push_back(k);
  }
  return out;
}

bool chosen(const run::RunResult& r, const run::MethodResult& m) { return &m == &r.result(); }
std::string row_open(const run::RunResult& r, const run::MethodResult& m) {
  return fmt::format("<tr data-method=\"{}\"{}>", esc(m.plan.method_name()), chosen(r, m) ? " class=\"chosen\"" : "");
}
std::string method_cell(const run::RunResult& r, const run::MethodResult& m) {
  return "<td>" + esc(m.plan.method_name()) + (chosen(r, m) ? " (chosen)" : "") + "</td>";
}

std::string value_text(const scenario::KeyValue& kv) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) return v;
        else if constexpr (std::is_same_v<T, double>) return fmt::format("{:g}", v);
        else return fmt::format("{}", v);
      },
      kv.value);
}

std::string scenario_section(const scenario::Scenario& s, const run::RunResult& r) {
  std::string h = section("scenario", "Scenario",
                          "The field, the machine and the settings the run used, defaults and --set overrides applied. Units are "
                          "in the key names (_m metres, _s seconds, _m_s metres per second); every key is listed at the end of the page.");
  static const std::set<std::string> kKeys{"name", "field.width_m", "field.length_m", "field.headland_m", "field.boundary_file",
                                           "tractor.name", "tractor.min_turn_radius_m", "tractor.length_m", "tractor.width_m",
                                           "implement.kind", "implement.width_m", "implement.speed_m_s", "plan.peripheral",
                                           "plan.inner_pattern", "plan.turn_policy", "plan.section_m", "plan.fleet_assignment",
                                           "time_model.kind", "time_model.stochastic.replications", "time_model.stochastic.seed",
                                           "accounting", "clearance.mode", "clearance.margin_m"};
  std::vector<std::string> rows;
  for (const auto& kv : scenario::flatten(s))
    if (kKeys.count(kv.key_path)) rows.push_back("<tr>" + td(kv.key_path) + td(value_text(kv)) + "</tr>\n");
  if (!s.fleet.empty()) rows.push_back("<tr>" + td("fleet (machines)") + td(fmt::format("{}", r.result().agents.size())) + "</tr>\n");
  // Three tables side by side: the list is long and its rows are short.
  constexpr std::size_t kColumns = 3;
  const std::size_t per = std::max<std::size_t>(1, (rows.size() + kColumns - 1) / kColumns);
  h += "<div class=\"columns\">\n";
  for (std::size_t i = 0; i < rows.size(); i += per) {
    h += "<table class=\"kv\">\n" + heads({"key", "value"});
    for (std::size_t j = i; j < std::min(rows.size(), i + per); ++j) h += rows[j];
    h += "</table>\n";
  }
  return h + "</div>\n</section>\n";
}

std::string methods_section(const scenario::Scenario& s, const run::RunResult& r) {
  std::string h = section("methods", "Methods",
                          "Each peripheral method simulated: its total time and what it is made of, per kind of operation "
                          "(the number of operations in brackets). A fleet's total is its makespan, and its breakdown adds up "
                          "every machine's work.");
  const auto kinds = kinds_used(r);
  h += "<table class=\"methods\">\n<tr><th>method</th><th>total (s)</th><th>total (h)</th><th>h/ha</th>";
  for (const int k : kinds) h += fmt::format("<th>{} (s)</th>", route::name(static_cast<OpKind>(k)));
  h += "</tr>\n";
  for (const auto& m : r.methods) {
    const double ha = m.area.field_m2 / 1e4;
    h += row_open(r, m) + method_cell(r, m) + "<td class=\"num total\">" + num(m.total_s) + "</td>" + td_num(num(m.total_s / 3600)) +
         td_num(num(ha > 0 ? m.total_s / 3600 / ha : 0.0));
    for (const int k : kinds)
      h += m.count_by_kind[k] > 0 ? td_num(fmt::format("{} <span class=\"ops\">({:.6g})</span>", num(m.time_by_kind_s[k]), m.count_by_kind[k]))
                                  : td_num("–");
    h += "</tr>\n";
  }
  h += "</table>\n";
  std::string notes;
  for (const auto& m : r.methods) {
    if (!m.plan.incomplete.empty()) notes += fmt::format("<li>{}: not eligible: {}</li>\n", esc(m.plan.method_name()), esc(m.plan.incomplete));
    for (const auto& f : m.plan.flags) notes += fmt::format("<li>{}: does not fit: {}</li>\n", esc(m.plan.method_name()), esc(f));
  }
  for (const auto& sk : r.skipped) notes += fmt::format("<li>{}: skipped: {}</li>\n", esc(sk.method), esc(sk.why.reason));
  for (const auto& d : r.result().plan.driven) notes += fmt::format("<li>{}: driven: {}</li>\n", esc(r.result().plan.method_name()), esc(d));
  if (!notes.empty()) h += "<ul class=\"notes\">\n" + notes + "</ul>\n";

  h += "<h3>Closed forms</h3>\n<p class=\"explain\">The paper's formulas for the same field and method beside the simulated "
       "total, and how far the simulation lies from each (%). The published form exists only where the paper printed one.</p>\n";
  h += "<table class=\"closed-form\">\n" +
       heads({"method", "simulated (s)", "published (s)", "vs published (%)", "exact (s)", "vs exact (%)", "repaired (s)", "vs repaired (%)"});
  std::string cf_notes;
  for (const auto& m : r.methods) {
    h += row_open(r, m) + method_cell(r, m) + td_num(num(m.total_s));
    if (const auto& cf = m.closed_form) {
      h += cf->published_s ? td_num(num(*cf->published_s)) + td_num(rel(m.total_s, *cf->published_s)) : td_num("n/a") + td_num("");
      h += td_num(num(cf->exact_s)) + td_num(rel(m.total_s, cf->exact_s)) + td_num(num(cf->repaired_s)) + td_num(rel(m.total_s, cf->repaired_s));
      if (!cf->note.empty()) cf_notes += fmt::format("<li>{}: {}</li>\n", esc(m.plan.method_name()), esc(cf->note));
    } else {
      h += fmt::format("<td colspan=\"6\">none ({})</td>", esc(no_closed_form_reason(s)));
    }
    h += "</tr>\n";
  }
  h += "</table>\n";
  if (!cf_notes.empty()) h += "<ul class=\"notes\">\n" + cf_notes + "</ul>\n";

  h += "<h3>Efficiency and area</h3>\n<p class=\"explain\">Field efficiency is the theoretical time (the area at the working "
       "width and speed, no manoeuvres) over the total; the capacity counts the area actually worked.</p>\n";
  h += "<table class=\"efficiency\">\n" + heads({"method", "field efficiency", "capacity (ha/h)", "worked (m²)", "unplowed (m²)", "plowed twice (m²)"});
  for (const auto& m : r.methods)
    h += row_open(r, m) + method_cell(r, m) + td_num(num(m.field_efficiency(), 3)) + td_num(num(m.capacity_ha_h(), 4)) +
         td_num(num(m.area.worked_m2)) + td_num(num(m.area.unplowed_m2)) + td_num(num(m.area.plowed_twice_m2)) + "</tr>\n";
  h += "</table>\n";

  h += "<h3>Clearance</h3>\n<p class=\"explain\">The tractor-and-implement footprint swept along every operation against the "
       "field's bunds: how many operations leave the field (or its margin), and the worst clearance: negative when the machine "
       "reaches beyond a bund by that much.</p>\n";
  if (!r.result().clearance.checked) return h + "<p>Not checked (clearance.mode: off).</p>\n</section>\n";
  h += "<table class=\"clearance\">\n" + heads({"method", "operations checked", "leaving the field", "worst clearance (m)", "worst operation", "bund"});
  for (const auto& m : r.methods) {
    const auto& c = m.clearance;
    h += row_open(r, m) + method_cell(r, m) + td_num(fmt::format("{}", c.checked_ops)) + td_num(fmt::format("{}", c.leaving));
    if (c.worst_op)
      h += td_num(num(c.worst().min_clearance_m, 3)) + td(fmt::format("#{} {}", *c.worst_op, route::label(m.plan.ops[*c.worst_op]))) +
           td(c.bunds[c.worst().edge]);
    else
      h += td_num("") + td("") + td("");
    h += "</tr>\n";
  }
  return h + "</table>\n</section>\n";
}

std::string chart_section(const run::RunResult& r) {
  std::string h = section("breakdown", "Time breakdown",
                          "Each method's total as bars of its parts. The second chart leaves the working passes out: the methods "
                          "differ mostly in their manoeuvres, which are thin beside the passes in the first.");
  // A fleet's parts are every machine's time added: more than its makespan, and said so.
  const bool fleet = r.result().agents.size() > 1;
  BarChart all;
  all.title = fleet ? "machine time per method and kind of operation (every machine's added; not the makespan)"
                    : "time per method and kind of operation";
  all.value_label = fleet ? "machine time (s)" : "time (s)";
  for (int k = 0; k < route::kOpKinds; ++k) {
    all.parts.emplace_back(route::name(static_cast<OpKind>(k)));
    all.colours.emplace_back(kind_colour(static_cast<OpKind>(k)));  // as the map colours them
  }
  for (std::size_t i = 0; i < r.methods.size(); ++i) {
    const auto& m = r.methods[i];
    all.bars.emplace_back(m.plan.method_name());
    all.values.emplace_back(m.time_by_kind_s.begin(), m.time_by_kind_s.end());
    if (chosen(r, m)) all.marked = i;
  }
  BarChart manoeuvres = all;
  manoeuvres.title = "manoeuvres only (all but the working passes)";
  for (auto& row : manoeuvres.values) row[static_cast<std::size_t>(OpKind::work)] = 0.0;
  return h + "<div class=\"figure\">\n" + stacked_bars_svg(all) + "</div>\n<div class=\"figure\">\n" + stacked_bars_svg(manoeuvres) +
         "</div>\n</section>\n";
}

std::string map_section(const scenario::Scenario& s, const run::RunResult& r, std::string_view title) {
  std::string h = section("map", "Field map",
                          fmt::format("The {} plan as driven: every pass and manoeuvre along its path, coloured by kind and turn "
                                      "type, reverse segments dashed; crosses mark operations that leave the field.",
                                      r.result().plan.method_name()));
  return h + "<div class=\"figure map\">\n" + map_svg(s, r.result(), std::string(title)) + "</div>\n</section>\n";
}

std::string shape_section(const scenario::Scenario& s, const run::RunResult& r) {
  const auto& f = s.field;
  std::string h = section("shape", "Field shape",
                          "The field is given by its boundary: its size in the frame of the passes, its edges and the angle the "
                          "passes run at.");
  h += "<table class=\"kv\">\n" + heads({"quantity", "value"});
  const field::Rect e = field::extent(f);
  if (field::is_polygon(f)) h += "<tr>" + td("edges") + td_num(fmt::format("{}", f.framed_m.size())) + "</tr>\n";
  h += "<tr>" + td("across the passes (m)") + td_num(fmt::format("{:.6g}", e.width())) + "</tr>\n";
  h += "<tr>" + td("along the passes (m)") + td_num(fmt::format("{:.6g}", e.height())) + "</tr>\n";
  h += "<tr>" + td("area (ha)") + td_num(num(r.result().area.field_m2 / 1e4, 3)) + "</tr>\n";
  h += "<tr>" + td("driving angle (° from east)") + td_num(num(f.frame.driving_angle_deg)) + "</tr>\n";
  if (f.frame.angles_tried > 0) h += "<tr>" + td("driving angles tried") + td_num(fmt::format("{}", f.frame.angles_tried)) + "</tr>\n";
  if (!f.boundary_crs.empty()) h += "<tr>" + td("boundary CRS") + td(f.boundary_crs) + "</tr>\n";
  h += "</table>\n";
  if (field::is_polygon(f)) {
    h += "<table class=\"edges\">\n" + heads({"edge", "from x (m)", "from y (m)"});
    for (std::size_t i = 0; i < f.framed_m.size(); ++i)
      h += "<tr>" + td(i < f.edge_names.size() ? f.edge_names[i] : fmt::format("edge {}", i)) + td_num(num(f.framed_m[i].x())) +
           td_num(num(f.framed_m[i].y())) + "</tr>\n";
    h += "</table>\n";
  }
  return h + "</section>\n";
}

std::string fleet_section(const run::MethodResult& m) {
  std::string h = section("fleet", "Fleet",
                          fmt::format("{} machines share the field; the {} plan's makespan is when the last of them ends. Busy is "
                                      "a machine's operations, waiting is being held for another's work, idle the rest of the makespan.",
                                      m.agents.size(), m.plan.method_name()));
  h += fmt::format("<p class=\"headline\">makespan {} s ({}), field efficiency {:.3f} of all machines working at once</p>\n", num(m.total_s),
                   hours_text(m.total_s, m.area.field_m2), m.field_efficiency());
  h += "<table class=\"agents\">\n" +
       heads({"machine", "tractor", "lands", "periphery", "enters (s)", "leaves (s)", "busy (s)", "waiting (s)", "idle (s)", "worked (m²)"});
  for (const auto& a : m.agents) {
    std::string lands;
    for (const int l : a.lands) lands += (lands.empty() ? "" : ", ") + std::to_string(l);
    h += "<tr>" + td_num(fmt::format("{}", a.agent + 1)) + td(a.name) + td(lands) + td(a.periphery ? "yes" : "no") + td_num(num(a.enter_s)) +
         td_num(num(a.leave_s)) + td_num(num(a.busy_s)) + td_num(num(a.waiting_s)) + td_num(num(a.idle_s)) + td_num(num(a.worked_m2)) + "</tr>\n";
  }
  h += "</table>\n";
  double waited_s = 0.0;
  for (const auto& w : m.waits) waited_s += w.end_s - w.start_s;
  h += fmt::format("<p>waits: {} ({} s in all)</p>\n", m.waits.size(), num(waited_s));
  return h + "<pre>" + esc(fleet_text(m)) + "</pre>\n</section>\n";
}

std::string replications_section(const scenario::Scenario& s, const run::RunResult& r) {
  const auto& d = s.time_model.stochastic;
  std::string h = section("replications", "Replications",
                          fmt::format("The run repeated {} times with each manoeuvre's time drawn with the measured scatter ({}, seed "
                                      "{}); the totals above are the deterministic ones. Percentiles are by nearest rank; p fastest is "
                                      "how often best would have chosen the method.",
                                      d.replications, timing::name(d.distribution), d.seed));
  const bool best = s.plan.peripheral == plan::kBest;
  h += "<table class=\"replications\">\n<tr><th>method</th><th>mean (s)</th><th>sd (s)</th><th>p05 (s)</th><th>p50 (s)</th><th>p95 (s)</th>" +
       std::string(best ? "<th>p fastest (%)</th>" : "") + "</tr>\n";
  for (const auto& m : r.methods) {
    const auto& t = m.replications->total;
    h += row_open(r, m) + method_cell(r, m) + td_num(num(t.mean_s)) + td_num(num(t.sd_s)) + td_num(num(t.p05_s)) + td_num(num(t.p50_s)) +
         td_num(num(t.p95_s)) + (best ? td_num(num(m.replications->p_fastest * 100, 1)) : "") + "</tr>\n";
  }
  return h + "</table>\n<pre>" + esc(replications_text(s, r)) + "</pre>\n</section>\n";
}

}  // namespace

std::string html_report(const scenario::Scenario& s, const run::RunResult& r, const Provenance& p, std::string_view title) {
  const auto& m = r.result();
  const bool shape = !s.field.boundary_m.empty() || field::is_polygon(s.field);
  std::string h = fmt::format("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                              "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                              "<title>tillsim report: {0}</title>\n<style>\n{1}</style>\n</head>\n<body>\n<header>\n<h1>{0}</h1>\n"
                              "<p class=\"sub\">tillsim {2} report of {3} (scenario hash {4})</p>\n</header>\n",
                              esc(title), kStyle, core::version(), esc(p.scenario_path), p.scenario_hash);
  h += "<nav><a href=\"#report-scenario\">Scenario</a><a href=\"#report-methods\">Methods</a><a href=\"#report-breakdown\">Breakdown</a><a href=\"#report-map\">Map</a>";
  if (shape) h += "<a href=\"#report-shape\">Shape</a>";
  if (!m.agents.empty()) h += "<a href=\"#report-fleet\">Fleet</a>";
  if (m.replications) h += "<a href=\"#report-replications\">Replications</a>";
  h += "<a href=\"#report-summary\">Summary</a><a href=\"#report-echo\">Every key</a></nav>\n";
  h += fmt::format("<p class=\"headline\">{}method {}: total {} s ({}); field efficiency {:.3f}</p>\n",
                   s.plan.peripheral == plan::kBest ? "fastest " : "", esc(m.plan.method_name()), num(m.total_s),
                   hours_text(m.total_s, m.area.field_m2), m.field_efficiency());
  h += scenario_section(s, r) + methods_section(s, r) + chart_section(r) + map_section(s, r, title);
  if (shape) h += shape_section(s, r);
  if (!m.agents.empty()) h += fleet_section(m);
  if (m.replications) h += replications_section(s, r);
  h += section("summary", "Text summary", "What tillsim run prints for the same scenario.") + "<pre>" + esc(summary_text(s, r, title)) +
       "</pre>\n</section>\n";
  h += section("echo", "Every key", "The scenario as run, every key with its value (JSON, which YAML readers read too).") + "<pre>" +
       esc(nlohmann::ordered_json::parse(scenario::echo_json(s)).dump(2)) + "</pre>\n</section>\n";
  return h + fmt::format("<footer>Written by tillsim {}; the same scenario gives the same page.</footer>\n</body>\n</html>\n", core::version());
}

}  // namespace tillsim::report
