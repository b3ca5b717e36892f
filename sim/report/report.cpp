#include "tillsim/report/report.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tillsim/core/tidy.hpp"
#include "tillsim/core/version.hpp"
#include "tillsim/report/field_map.hpp"
#include "tillsim/run/driving_angle.hpp"
#include "tillsim/run/fleet.hpp"
#include "tillsim/run/replications.hpp"
#include "tillsim/timing/noise.hpp"
#include "tillsim/scenario/echo.hpp"
#include "tillsim/scenario/load.hpp"
#include "rotary_report.hpp"

namespace tillsim::report {
namespace {

using json = nlohmann::ordered_json;
using core::tidy;
using route::OpKind;

/// The scenario's echo, as an object of the summary.
json scenario_json(const scenario::Scenario& s) { return json::parse(scenario::echo_json(s)); }

json relative(double sim, const std::optional<double>& ref) {
  return ref ? json(tidy((sim - *ref) / *ref)) : json(nullptr);
}

json clearance_json(const run::MethodResult& r) {
  const auto& c = r.clearance;
  if (!c.checked) return nullptr;
  json by_bund;
  for (std::size_t e = 0; e < c.leaving_by_bund.size(); ++e) by_bund[c.bunds[e]] = c.leaving_by_bund[e];
  json j{{"operations_checked", c.checked_ops}, {"leaving_field", c.leaving}, {"leaving_by_bund", by_bund}};
  if (c.worst_op) {
    const auto& w = c.worst();
    const auto& op = r.plan.ops[*c.worst_op];
    j["worst"] = {{"seq", *c.worst_op},
                  {"operation", route::label(op)},
                  {"min_clearance_m", tidy(w.min_clearance_m)},
                  {"leaves_field", w.crosses},
                  {"bund", c.bunds[w.edge]},
                  {"x_m", tidy(w.worst.p.x())},
                  {"y_m", tidy(w.worst.p.y())},
                  {"heading_rad", tidy(w.worst.heading_rad)},
                  {"along_path_m", tidy(w.s_m)}};
  } else {
    j["worst"] = nullptr;
  }
  return j;
}

/// A count as JSON: an integer when it is whole (discrete plans), else the weighted count.
json count_json(double n) {
  if (n == std::floor(n) && std::abs(n) < 9e15) return json(static_cast<std::int64_t>(n));
  return json(tidy(n));
}

/// events.csv's interval_m: a turn's interval, a corner's reverse distance, else 0.
double interval_column(const route::Operation& op) {
  return op.kind == OpKind::turn ? op.paper.turn_interval_m : op.kind == OpKind::corner ? op.paper.corner_reverse_m : 0.0;
}

/// A polygon's vertices as [[x, y], ...], to the 0.1 mm.
json polygon_json(const field::Polygon& v) {
  json out = json::array();
  for (const auto& p : v) out.push_back({tidy(std::round(p.x() * 1e4) / 1e4), tidy(std::round(p.y() * 1e4) / 1e4)});
  return out;
}

json spread_json(const run::Spread& x) {
  return {{"mean_s", tidy(x.mean_s)}, {"sd_s", tidy(x.sd_s)}, {"sem_s", tidy(x.sem_s)},
          {"p05_s", tidy(x.p05_s)},   {"p50_s", tidy(x.p50_s)}, {"p95_s", tidy(x.p95_s)}};
}

/// A method's replications: the spread of its total and of each breakdown item.
json replications_json(const run::MethodReplications& reps) {
  json j = {{"count", reps.total_s.size()}};
  j.update(spread_json(reps.total));
  json by_kind;
  for (int k = 0; k < route::kOpKinds; ++k) by_kind[route::name(static_cast<OpKind>(k))] = spread_json(reps.by_kind[k]);
  j["breakdown_s"] = by_kind;
  return j;
}

/// The noise a stochastic run draws: the rule, and each type's residuals.
json stochastic_json(const scenario::Scenario& s, const run::RunResult& r) {
  const auto& d = s.time_model.stochastic;
  json classes;
  for (int c = 0; c < timing::kNoiseClasses; ++c) {
    const auto& x = (*r.noise)[c];
    classes[timing::name(static_cast<timing::NoiseClass>(c))] =
        x.residuals == 0 ? json(nullptr)
                         : json{{"residuals", x.residuals}, {c == static_cast<int>(timing::NoiseClass::arc_speed) ? "sd_m_s" : "sd_s", tidy(x.sd)}};
  }
  json j = {{"replications", d.replications},
            {"seed", d.seed},
            {"distribution", timing::name(d.distribution)},
            {"data", d.data.empty() ? json("the paper's appendices (built in)") : json(d.data)},
            {"rule", run::kReplicationRule},
            {"noise", classes}};
  if (s.plan.peripheral == plan::kBest) {
    json p = json::object();
    for (const auto& m : r.methods) p[m.plan.method_name()] = tidy(m.replications->p_fastest);
    j["p_fastest"] = p;
  }
  return j;
}

/// A fleet's run: its makespan, each machine's times and work, the waits and the machines'
/// separation.
json fleet_json(const run::MethodResult& r) {
  json agents = json::array();
  for (const auto& a : r.agents)
    agents.push_back({{"agent", a.agent},
                      {"entry", a.entry},
                      {"name", a.name},
                      {"enter_s", tidy(a.enter_s)},
                      {"leave_s", tidy(a.leave_s)},
                      {"busy_s", tidy(a.busy_s)},
                      {"waiting_s", tidy(a.waiting_s)},
                      {"idle_s", tidy(a.idle_s)},
                      {"worked_m2", tidy(a.worked_m2)},
                      {"lands", a.lands},
                      {"periphery", a.periphery},
                      {"rotary_tiller", a.rotary ? detail::rotary_json(*a.rotary) : json(nullptr)}});
  json waits = json::array();
  for (const auto& w : r.waits)
    waits.push_back({{"agent", w.agent}, {"before_op", w.before_op}, {"start_s", tidy(w.start_s)}, {"end_s", tidy(w.end_s)}, {"why", w.why}});
  const auto& sep = r.separation;
  json separation = nullptr;
  if (sep.checked)
    separation = {{"samples", sep.samples},
                  {"overlapping", sep.overlapping},
                  {"min_distance_m", sep.min_distance_m ? json(tidy(*sep.min_distance_m)) : json(nullptr)},
                  {"at_s", tidy(sep.at_s)},
                  {"between", {sep.agent_a, sep.agent_b}}};
  return {{"makespan_s", tidy(r.total_s)},
          {"field_efficiency", tidy(r.field_efficiency())},
          {"rule", run::kFleetRule},
          {"agents", agents},
          {"waits", waits},
          {"separation", separation}};
}

json method_json(const run::MethodResult& r) {
  json j;
  j["method"] = r.plan.method_name();
  j["total_s"] = tidy(r.total_s);
  j["total_h"] = tidy(r.total_s / 3600);
  j["h_per_ha"] = r.area.field_m2 > 0 ? json(tidy(r.total_s / 3600 / (r.area.field_m2 / 1e4))) : json(nullptr);
  json breakdown, counts;
  for (int k = 0; k < route::kOpKinds; ++k) {
    breakdown[route::name(static_cast<OpKind>(k))] = tidy(r.time_by_kind_s[k]);
    counts[route::name(static_cast<OpKind>(k))] = count_json(r.count_by_kind[k]);
  }
  j["breakdown_s"] = breakdown;
  j["counts"] = counts;
  json turns = json::object();
  for (const auto& [type, n] : r.turns_by_type) turns[type] = count_json(n);
  j["turns_by_type"] = turns;
  if (r.closed_form) {
    const auto& cf = *r.closed_form;
    j["closed_form"] = {{"published_s", cf.published_s ? json(tidy(*cf.published_s)) : json(nullptr)},
                        {"exact_s", tidy(cf.exact_s)},
                        {"repaired_s", tidy(cf.repaired_s)},
                        {"rel_diff_published", relative(r.total_s, cf.published_s)},
                        {"rel_diff_exact", relative(r.total_s, cf.exact_s)},
                        {"rel_diff_repaired", relative(r.total_s, cf.repaired_s)},
                        {"note", cf.note.empty() ? json(nullptr) : json(cf.note)}};
  } else {
    j["closed_form"] = nullptr;  // the paper has no formula for this method
  }
  j["incomplete"] = r.plan.incomplete.empty() ? json(nullptr) : json(r.plan.incomplete);
  j["flags"] = r.plan.flags;
  j["driven"] = r.plan.driven;
  j["theoretical_time_s"] = tidy(r.theoretical_time_s);
  j["field_efficiency"] = tidy(r.field_efficiency());
  j["effective_field_capacity_ha_h"] = tidy(r.capacity_ha_h());
  json area;
  area["field_m2"] = tidy(r.area.field_m2);
  area["worked_m2"] = tidy(r.area.worked_m2);
  json by_kind;
  for (int k = 0; k < route::kOpKinds; ++k)
    if (r.area.worked_by_kind_m2[k] > 0) by_kind[route::name(static_cast<OpKind>(k))] = tidy(r.area.worked_by_kind_m2[k]);
  area["worked_by_kind_m2"] = by_kind;
  area["unplowed_m2"] = tidy(r.area.unplowed_m2);
  area["plowed_twice_m2"] = tidy(r.area.plowed_twice_m2);
  auto notes = [](const std::vector<plan::AreaNote>& ns) {
    json a = json::array();
    for (const auto& n : ns) a.push_back({{"area_m2", tidy(n.area_m2)}, {"reason", n.reason}});
    return a;
  };
  area["unplowed"] = notes(r.area.unplowed);
  area["plowed_twice"] = notes(r.area.plowed_twice);
  j["area"] = area;
  j["clearance"] = clearance_json(r);
  if (r.replications) j["replications"] = replications_json(*r.replications);
  if (!r.agents.empty()) j["fleet"] = fleet_json(r);
  double sum = 0.0;
  for (const auto& rec : r.records) sum += rec.duration_s;
  // A fleet's durations add up to its machines' busy time, not to its makespan.
  double busy = r.total_s;
  if (!r.agents.empty()) {
    busy = 0.0;
    for (const auto& a : r.agents) busy += a.busy_s;
  }
  // events: the kernel's, two per operation (its start and its end); operations: rows of events.csv.
  j["checks"] = {{"events", r.events},
                 {"operations", r.records.size()},
                 {"durations_sum_s", tidy(sum)},
                 {"durations_add_up", std::abs(sum - busy) <= 1e-9 * std::max(1.0, busy)},
                 {"time_monotonic", r.time_monotonic}};
  return j;
}

/// What leaving means: the field, or the margin when there is one.
std::string leave_what(const run::ClearanceReport& c) {
  return c.margin_m > 0 ? fmt::format("the field's {:g} m margin", c.margin_m) : std::string("the field");
}

/// A method's line in the table of methods: how many of its operations leave the field and how far
/// the worst reaches beyond it; nothing when clearance is off.
std::string leaving_text(const run::ClearanceReport& c) {
  if (!c.checked) return "";
  if (c.leaving == 0) return fmt::format("  {} operations, none leaves {}", c.checked_ops, leave_what(c));
  return fmt::format("  {} of {} operations leave {}, the worst by {:.2f} m", c.leaving, c.checked_ops, leave_what(c),
                     c.margin_m - c.worst().min_clearance_m);
}

/// A method's flags in the table of methods (plan::Plan::flags).
std::string flags_text(const plan::Plan& p) {
  std::string out;
  for (const auto& f : p.flags) out += "  [does not fit: " + f + "]";
  return out;
}

}  // namespace

std::string clearance_text(const run::MethodResult& m) {
  const auto& c = m.clearance;
  if (!c.checked) return "clearance: not checked (clearance.mode: off)\n";
  std::string out = fmt::format("clearance: {} operations swept with the footprint; {} leave {}", c.checked_ops, c.leaving,
                                leave_what(c));
  std::string by;
  for (std::size_t e = 0; e < c.leaving_by_bund.size(); ++e)
    if (c.leaving_by_bund[e] > 0) by += fmt::format("{}{} {}", by.empty() ? "" : ", ", c.bunds[e], c.leaving_by_bund[e]);
  out += by.empty() ? "\n" : fmt::format(" (over the bund: {})\n", by);
  if (m.plan.accounting == plan::Accounting::fractional)
    out += "  (fractional accounting: each swept operation stands for several, so these count operations, not passes and manoeuvres)\n";
  if (c.worst_op) {
    const auto& w = c.worst();
    out += fmt::format("  worst: #{} {}, {} {:.3f} m {} the {} bund, at ({:.2f}, {:.2f}) m\n", *c.worst_op,
                       route::label(m.plan.ops[*c.worst_op]), w.crosses ? "reaching" : "clearing", std::abs(w.min_clearance_m),
                       w.crosses ? "beyond" : "inside", c.bunds[w.edge], w.worst.p.x(), w.worst.p.y());
  }
  return out;
}



const std::vector<std::string_view>& event_columns() {
  static const std::vector<std::string_view> columns{
      "seq",     "agent",  "kind", "part", "start_s", "end_s", "duration_s",  "weight",         "length_m",    "interval_m",    "turn_type",
      "section", "lap",    "x0_m", "y0_m", "x1_m",    "y1_m",  "heading_rad", "worked_area_m2", "clearance_m", "clearance_bund"};
  return columns;
}

std::vector<EventRow> event_rows(const run::MethodResult& r) {
  std::vector<std::size_t> order = r.firing_order;
  if (order.empty())
    for (std::size_t i = 0; i < r.plan.ops.size(); ++i) order.push_back(i);
  std::vector<EventRow> rows;
  rows.reserve(order.size() + r.waits.size());
  std::size_t next_wait = 0;
  for (const std::size_t i : order) {
    const auto& op = r.plan.ops[i];
    const auto& rec = r.records[i];
    for (; next_wait < r.waits.size() && r.waits[next_wait].start_s <= rec.start_s; ++next_wait) {
      const auto& w = r.waits[next_wait];
      const auto& held = r.plan.ops[w.before_op];
      EventRow row;
      row.seq = w.before_op;
      row.agent = w.agent;
      row.kind = "wait";
      row.part = route::name(held.part);
      row.start_s = w.start_s;
      row.end_s = w.end_s;
      row.duration_s = w.end_s - w.start_s;
      row.section = held.section;
      row.lap = held.lap;
      row.x0_m = row.x1_m = held.start.x();
      row.y0_m = row.y1_m = held.start.y();
      row.heading_rad = held.heading_rad;
      rows.push_back(row);
    }
    const auto* c = r.clearance.checked && r.clearance.by_op[i] ? &*r.clearance.by_op[i] : nullptr;
    EventRow row;
    row.seq = i;
    row.agent = rec.agent;
    row.kind = route::name(op.kind);
    row.part = route::name(op.part);
    row.start_s = rec.start_s;
    row.end_s = rec.end_s;
    row.duration_s = rec.duration_s;
    row.weight = op.weight;
    row.length_m = op.paper.length_m;
    row.interval_m = interval_column(op);
    row.turn_type = op.turn_type ? turn::name(*op.turn_type) : "";
    row.section = op.section;
    row.lap = op.lap;
    row.x0_m = op.start.x();
    row.y0_m = op.start.y();
    row.x1_m = op.end.x();
    row.y1_m = op.end.y();
    row.heading_rad = op.heading_rad;
    row.worked_area_m2 = op.worked_area_m2();
    if (c) {
      row.clearance_m = c->min_clearance_m;
      row.clearance_bund = r.clearance.bunds[c->edge];
    }
    rows.push_back(row);
  }
  return rows;
}

std::string events_csv(const run::MethodResult& r) {
  std::string out;
  for (const auto column : event_columns()) out += fmt::format("{}{}", out.empty() ? "" : ",", column);
  out += "\n";
  for (const EventRow& e : event_rows(r)) {
    // A wait's weight is written 0, not 0.0 as {:.6g} would (the columns as they have always been).
    out += fmt::format("{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6g},{:.6f},{:.6f},{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.6f},{:.6f},{},{}\n",
                       e.seq, e.agent, e.kind, e.part, e.start_s, e.end_s, e.duration_s, e.weight, e.length_m, e.interval_m,
                       e.turn_type, e.section, e.lap, e.x0_m, e.y0_m, e.x1_m, e.y1_m, e.heading_rad, e.worked_area_m2,
                       e.clearance_m ? fmt::format("{:.4f}", *e.clearance_m) : "", e.clearance_bund);
  }
  return out;
}

std::string summary_json(const scenario::Scenario& s, const run::RunResult& r, const Provenance& p) {
  const auto& best = r.result();
  json j = method_json(best);
  j["peripheral"] = s.plan.peripheral;
  j["accounting"] = plan::name(s.accounting);
  if (s.plan.peripheral == plan::kBest) {
    json all = json::object();
    for (const auto& m : r.methods) all[m.plan.method_name()] = method_json(m);
    j["methods"] = all;
    json skipped = json::object();
    for (const auto& sk : r.skipped) skipped[sk.method] = sk.why.reason;
    j["skipped"] = skipped;
  }
  j["rotary_tiller"] = detail::rotary_json(best);
  if (best.replications) j["stochastic"] = stochastic_json(s, r);
  if (!best.agents.empty()) {
    j["makespan_s"] = tidy(best.total_s);
    j["agents"] = j["fleet"]["agents"];
  }
  // A field given by its boundary: where the field frame of every x, y here and in events.csv lies.
  if (!s.field.boundary_m.empty() || field::is_polygon(s.field)) {
    const auto& f = s.field;
    j["field_frame"] = {{"driving_angle_deg", f.frame.driving_angle_deg},
                        {"origin_m", {f.frame.origin_m.x(), f.frame.origin_m.y()}},
                        {"across", {f.frame.across().x(), f.frame.across().y()}},
                        {"along", {f.frame.along().x(), f.frame.along().y()}},
                        {"sides", f.side_names},
                        {"boundary_crs", f.boundary_crs},
                        {"boundary_origin_m", {f.boundary_origin_m.x(), f.boundary_origin_m.y()}},
                        {"note", "field-frame x, y are at origin_m + x·across + y·along in the boundary's local metres, "
                                 "which are boundary_origin_m less in boundary_crs (when it is not empty)"}};
    // Not its frame's rectangle: the polygon the planner worked, in the frame, and its edges' names.
    if (field::is_polygon(f)) j["field_frame"]["edges"] = f.edge_names, j["field_frame"]["polygon_m"] = polygon_json(f.framed_m);
    if (f.frame.angles_tried > 0)
      j["field_frame"]["driving_angle_search"] = {{"angles_tried", f.frame.angles_tried}, {"rule", run::kAngleSearchRule}};
  }
  j["scenario"] = scenario_json(s);
  j["provenance"] = {{"tillsim_version", core::version()},
                     {"scenario_path", p.scenario_path},
                     {"scenario_hash", p.scenario_hash}};
  return j.dump(2) + "\n";
}

std::string title(const scenario::Scenario& s, std::string_view scenario_path) {
  if (!s.name.empty()) return s.name;
  const std::string stem = std::filesystem::path(scenario_path).stem().string();
  return stem.empty() ? "scenario" : stem;
}

std::string_view no_closed_form_reason(const scenario::Scenario& s) {
  return field::is_polygon(s.field) ? "the paper's formulas are of rectangular fields" : "the paper has formulas for its four methods only";
}

std::string map_svg(const scenario::Scenario& s, const run::MethodResult& m, const std::string& title) {
  return field_map_svg(s.field, m, vehicle::make_footprint(s.tractor, s.implement), vehicle::reach(s.tractor, s.implement), title);
}

std::string hours_text(double total_s, double field_m2) {
  return fmt::format("{:.2f} h, {:.2f} h/ha", total_s / 3600, field_m2 > 0 ? total_s / 3600 / (field_m2 / 1e4) : 0.0);
}

std::string replications_text(const scenario::Scenario& s, const run::RunResult& r) {
  const auto& d = s.time_model.stochastic;
  const auto& reps = *r.result().replications;
  const auto& t = reps.total;
  std::string out = fmt::format(
      "replications: {} ({}, seed {}; each manoeuvre's time plus the measured scatter; the total above is the deterministic one)\n"
      "  total mean {:.2f} s (sd {:.2f} s, sem {:.2f} s); 5 % {:.2f} s, 50 % {:.2f} s, 95 % {:.2f} s (5-95 % band {:.2f} s)\n",
      d.replications, timing::name(d.distribution), d.seed, t.mean_s, t.sd_s, t.sem_s, t.p05_s, t.p50_s, t.p95_s, t.p95_s - t.p05_s);
  for (int k = 0; k < route::kOpKinds; ++k) {
    const auto& x = reps.by_kind[k];
    if (x.sd_s > 0) out += fmt::format("  {:<9} mean {:>10.2f} s, sd {:.2f} s, 5-95 % {:.2f} to {:.2f} s\n", route::name(static_cast<OpKind>(k)), x.mean_s, x.sd_s, x.p05_s, x.p95_s);
  }
  if (s.plan.peripheral == plan::kBest) {
    std::string shares;
    for (const auto& m : r.methods) shares += fmt::format("{}{} {:.1f} %", shares.empty() ? "" : ", ", m.plan.method_name(), m.replications->p_fastest * 100);
    out += fmt::format("  chosen in the replications (as best chooses): {}\n", shares);
  }
  return out;
}

std::string fleet_text(const run::MethodResult& m) {
  std::string out = fmt::format("fleet of {}: makespan {:.2f} s ({}), field efficiency {:.3f} of all machines working at once\n",
                                m.agents.size(), m.total_s, hours_text(m.total_s, m.area.field_m2), m.field_efficiency());
  for (const auto& a : m.agents) {
    // "land 3", "lands 1-6" for a block, "4 lands" for lands that are not one (round robin).
    const auto n = a.lands.size();
    const bool block = n > 1 && a.lands.back() - a.lands.front() + 1 == static_cast<int>(n);
    const std::string lands = n == 0 ? "" : n == 1 ? fmt::format("land {}", a.lands.front())
                                          : block  ? fmt::format("lands {}-{}", a.lands.front(), a.lands.back())
                                                   : fmt::format("{} lands", n);
    const std::string work = lands.empty() ? (a.periphery ? "the periphery" : "nothing") : lands + (a.periphery ? " and the periphery" : "");
    out += fmt::format("  machine {} ({}): {}; busy {:.2f} s, waiting {:.2f} s, idle {:.2f} s; worked {:.2f} m²\n", a.agent + 1, a.name,
                       work, a.busy_s, a.waiting_s, a.idle_s, a.worked_m2);
  }
  const auto& sep = m.separation;
  if (sep.checked && sep.min_distance_m)
    out += fmt::format("  machines' separation: {} instants with two machines in the field; {} ({} {} at {:.1f} s, machines {} and {})\n",
                       sep.samples, sep.overlapping == 0 ? "their footprints never overlap" : fmt::format("their footprints overlap at {}", sep.overlapping),
                       *sep.min_distance_m >= 0 ? "closest" : "deepest overlap", fmt::format("{:.2f} m", std::abs(*sep.min_distance_m)), sep.at_s,
                       sep.agent_a + 1, sep.agent_b + 1);
  return out;
}

std::string replications_csv(const run::RunResult& r) {
  std::string out = "replication,method,total_s";
  for (int k = 0; k < route::kOpKinds; ++k) out += fmt::format(",{}_s", route::name(static_cast<OpKind>(k)));
  out += "\n";
  if (r.methods.empty() || !r.methods.front().replications) return out;
  const std::size_t n = r.methods.front().replications->total_s.size();
  for (std::size_t k = 0; k < n; ++k)
    for (const auto& m : r.methods) {
      out += fmt::format("{},{},{:.6f}", k, m.plan.method_name(), m.replications->total_s[k]);
      for (double x : m.replications->by_kind_s[k]) out += fmt::format(",{:.6f}", x);
      out += "\n";
    }
  return out;
}

std::string summary_text(const scenario::Scenario& s, const run::RunResult& r, std::string_view title) {
  const auto& m = r.result();
  std::string out;
  if (field::is_polygon(s.field)) {
    const field::Rect e = field::extent(s.field);
    out += fmt::format("tillsim run: {} — field of {} edges, {:.6g} m across × {:.6g} m along the passes ({:.3f} ha), "
                       "headland {:g} m, {} accounting\n",
                       title, s.field.framed_m.size(), e.width(), e.height(), m.area.field_m2 / 1e4, s.field.headland_m,
                       plan::name(s.accounting));
  } else {
    out += fmt::format("tillsim run: {} — field {:g} m × {:g} m ({:.3f} ha), headland {:g} m, {} accounting\n",
                       title, s.field.width_m, s.field.length_m, m.area.field_m2 / 1e4,
                       s.field.headland_m, plan::name(s.accounting));
  }
  if (s.field.frame.angles_tried > 0)
    out += fmt::format("passes at {:.2f}° from east: the fastest of {} driving angles tried (plan.driving_angle_deg: best; "
                       "the search runs without the clearance check)\n",
                       s.field.frame.driving_angle_deg, s.field.frame.angles_tried);
  if (s.plan.peripheral == plan::kBest) {
    out += "methods simulated (peripheral: best):\n";
    for (const auto& x : r.methods)
      out += fmt::format("  {:<16} {:>10.2f} s  ({}){}{}{}{}\n", x.plan.method_name(), x.total_s,
                         hours_text(x.total_s, x.area.field_m2), leaving_text(x.clearance), flags_text(x.plan),
                         &x == &m ? "  <- chosen" : "", x.plan.incomplete.empty() ? "" : "  (not eligible: " + x.plan.incomplete + ")");
    for (const auto& sk : r.skipped) out += fmt::format("  {:<16} skipped: {}\n", sk.method, sk.why.reason);
  }
  out += fmt::format("method {}: total {:.2f} s ({})\n", m.plan.method_name(), m.total_s,
                     hours_text(m.total_s, m.area.field_m2));
  for (const auto& f : m.plan.flags) out += fmt::format("  does not fit: {} (priced by the paper's accounting all the same)\n", f);
  for (const auto& d : m.plan.driven) out += fmt::format("  driven: {}\n", d);
  for (int k = 0; k < route::kOpKinds; ++k)
    if (m.count_by_kind[k] > 0)
      out += fmt::format("  {:<9} {:>10.2f} s  {:>9.6g} ops\n", route::name(static_cast<OpKind>(k)), m.time_by_kind_s[k],
                         m.count_by_kind[k]);
  if (const auto& cf = m.closed_form) {
    out += fmt::format("closed form ({}): published {}, exact {:.2f} s ({:+.2f} %), repaired {:.2f} s ({:+.2f} %)\n",
                       m.plan.method_name(),
                       cf->published_s ? fmt::format("{:.2f} s ({:+.2f} %)", *cf->published_s, (m.total_s / *cf->published_s - 1) * 100)
                                       : std::string("n/a"),
                       cf->exact_s, (m.total_s / cf->exact_s - 1) * 100, cf->repaired_s, (m.total_s / cf->repaired_s - 1) * 100);
    if (!cf->note.empty()) out += fmt::format("  note: {}\n", cf->note);
  } else {
    out += fmt::format("closed form ({}): none ({})\n", m.plan.method_name(), no_closed_form_reason(s));
  }
  if (m.replications) out += replications_text(s, r);
  if (!m.agents.empty()) out += fleet_text(m);
  out += fmt::format("field efficiency {:.3f}, effective field capacity {:.4f} ha/h\n", m.field_efficiency(),
                     m.capacity_ha_h());
  out += fmt::format("area: worked {:.2f} m² of {:.2f} m²; unplowed {:.2f} m²; plowed twice {:.2f} m²\n", m.area.worked_m2,
                     m.area.field_m2, m.area.unplowed_m2, m.area.plowed_twice_m2);
  for (const auto& n : m.area.unplowed) out += fmt::format("  unplowed {:.2f} m²: {}\n", n.area_m2, n.reason);
  for (const auto& n : m.area.plowed_twice) out += fmt::format("  plowed twice {:.2f} m²: {}\n", n.area_m2, n.reason);
  out += clearance_text(m);
  out += detail::rotary_text(m);
  for (const auto& a : m.agents)
    if (a.rotary) out += fmt::format("machine {} ({}), over the jobs it worked: {}", a.agent + 1, a.name, detail::rotary_text(*a.rotary));
  return out;
}

}  // namespace tillsim::report
