// A fleet on one field: the method's plan shared out among the machines, driven as events, and the
// machines' footprints compared.
#include "tillsim/run/fleet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>

#include "tillsim/check/clearance.hpp"
#include "tillsim/path/path.hpp"
#include "tillsim/vehicle/footprint.hpp"

namespace tillsim::run {
namespace {

using route::OpKind;
using route::Operation;
using route::Part;

/// A plan's jobs: each inner land's operations (its last turn leads to the next land) and the
/// periphery (every operation after the last inner one).
struct Jobs {
  std::vector<int> lands;                                    ///< land numbers, in plan order
  std::vector<std::pair<std::size_t, std::size_t>> ranges;   ///< per land: [first, last)
  std::size_t periphery = 0;                                 ///< first operation after the lands
};

Jobs jobs_of(const plan::Plan& p) {
  Jobs j;
  for (std::size_t i = 0; i < p.ops.size(); ++i) {
    const Operation& op = p.ops[i];
    if (op.part != Part::inner) break;
    if (j.lands.empty() || j.lands.back() != op.section) {
      j.lands.push_back(op.section);
      j.ranges.emplace_back(i, i);
    }
    j.ranges.back().second = i + 1;
    j.periphery = i + 1;
  }
  return j;
}

path::Pose start_pose(const Operation& op) { return op.path.segments().empty() ? path::Pose{op.start, op.heading_rad} : op.path.start(); }
path::Pose end_pose(const Operation& op) {
  return op.path.segments().empty() ? path::Pose{op.end, op.heading_rad} : op.path.end();
}

/// A transfer from where `from` ended to where `to` starts, at turning radius r.
Operation transfer(const Operation& from, const Operation& to, double r_m) {
  Operation t;
  t.kind = OpKind::transfer;
  t.part = to.part;
  t.section = to.section;
  t.lap = to.lap;
  const path::Pose a = end_pose(from), b = start_pose(to);
  t.start = a.p;
  t.end = b.p;
  t.heading_rad = a.heading_rad;
  t.path = path::transfer(a, b, r_m);
  t.paper.length_m = t.path.length_m();
  return t;
}

/// Balanced contiguous blocks: lands [cut[a], cut[a+1]) to machine a, minimising the latest
/// expected end (entry + the block's time); ties to the earlier cut, so the answer is unique.
std::vector<std::size_t> balanced_cuts(const std::vector<std::vector<double>>& land_s, const std::vector<std::vector<double>>& join_s,
                                       const std::vector<double>& enter_s) {
  const std::size_t n = enter_s.size(), k = land_s.front().size();
  std::vector<std::vector<double>> prefix(n, std::vector<double>(k + 1, 0.0));
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t l = 0; l < k; ++l) prefix[a][l + 1] = prefix[a][l] + land_s[a][l];
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // best[a][l]: the least latest end when machines 0..a work lands [0, l); from[a][l]: where a's block starts.
  std::vector<std::vector<double>> best(n, std::vector<double>(k + 1, kInf));
  std::vector<std::vector<std::size_t>> from(n, std::vector<std::size_t>(k + 1, 0));
  // A block's last land does not turn onto the next one.
  const auto block = [&](std::size_t a, std::size_t i, std::size_t l) {
    return i == l ? 0.0 : enter_s[a] + prefix[a][l] - prefix[a][i] - join_s[a][l - 1];
  };
  for (std::size_t l = 0; l <= k; ++l) best[0][l] = block(0, 0, l);
  for (std::size_t a = 1; a < n; ++a)
    for (std::size_t l = 0; l <= k; ++l)
      for (std::size_t i = 0; i <= l; ++i) {
        const double v = std::max(best[a - 1][i], block(a, i, l));
        if (v < best[a][l]) best[a][l] = v, from[a][l] = i;
      }
  std::vector<std::size_t> cuts(n + 1, k);
  for (std::size_t a = n; a-- > 1;) cuts[a] = from[a][cuts[a + 1]];
  cuts[0] = 0;
  return cuts;
}

/// A note's part in the jobs of one machine or entry: the lands `lands` and, when `periphery`, the
/// periphery (AreaNote::by_land_m2).
double share_m2(const plan::AreaNote& n, const std::set<int>& lands, bool periphery) {
  double in_lands = 0.0, all_lands = 0.0;
  for (const auto& [land, a] : n.by_land_m2) {
    all_lands += a;
    if (lands.count(land)) in_lands += a;
  }
  return in_lands + (periphery ? n.area_m2 - all_lands : 0.0);
}

/// What the plans of several entries say of the jobs their machines work. Each plan's areas are
/// of its own machine (how far it moves a pass in beside a bund, how short its front stops): a
/// job's area is its own plan's, so each entry's notes are taken for the jobs its machines work,
/// named by the entry (`fleet[K]'s plan: ...`), and the fleet's account adds up as each plan's
/// does. Entries whose plans say the same give it once, as it is.
void gather_notes(plan::Plan& into, const std::map<int, plan::Plan>& plans, const std::map<int, std::set<int>>& lands_of,
                  int periphery_entry, bool word) {
  std::vector<int> working;  // the entries whose machines work some job, in entry order
  for (const auto& [e, p] : plans)
    if (!lands_of.at(e).empty() || e == periphery_entry) working.push_back(e);
  const plan::Plan& first = plans.at(working.front());
  const auto same = [&](auto member) {
    return std::all_of(working.begin(), working.end(), [&](int e) { return plans.at(e).*member == first.*member; });
  };
  const auto named = [&](int e, const std::string& what) { return word ? fmt::format("fleet[{}]'s plan: {}", e, what) : std::string(); };
  for (auto member : {&plan::Plan::unplowed, &plan::Plan::plowed_twice}) {
    if (same(member)) {
      into.*member = first.*member;
      continue;
    }
    (into.*member).clear();
    for (const int e : working)
      for (const plan::AreaNote& n : plans.at(e).*member) {
        const double a = share_m2(n, lands_of.at(e), e == periphery_entry);
        if (std::abs(a) <= 1e-9) continue;
        const bool part = std::abs(a - n.area_m2) > 1e-9;
        std::string why = named(e, n.reason);
        if (word && part) why += fmt::format(" ({:.2f} m² of its {:.2f} m² lie in the jobs its machines work)", a, n.area_m2);
        (into.*member).push_back({a, std::move(why), {}});
      }
  }
  for (auto member : {&plan::Plan::flags, &plan::Plan::driven}) {
    if (same(member)) {
      into.*member = first.*member;
      continue;
    }
    (into.*member).clear();
    for (const int e : working)
      for (const std::string& line : plans.at(e).*member) (into.*member).push_back(named(e, line));
  }
}

}  // namespace

std::variant<FleetPlan, plan::Infeasible> plan_fleet(const scenario::Scenario& s, const plan::PlanInput& in,
                                                     const plan::PeripheralMethod& method,
                                                     const std::vector<scenario::Machine>& machines,
                                                     const std::vector<std::unique_ptr<timing::TimeModel>>& models) {
  const std::size_t n = machines.size();
  // One plan per fleet entry: its machines are identical.
  std::map<int, plan::Plan> plans;
  for (std::size_t a = 0; a < n; ++a) {
    if (plans.count(machines[a].entry)) continue;
    plan::PlanInput pin = in;
    pin.tractor = machines[a].tractor;
    pin.implement = machines[a].implement;
    plan::Outcome o = plan::build_plan(pin, method, *models[a]);
    if (!o.ok()) {
      o.why.reason = fmt::format("fleet[{}]: {}", machines[a].entry, o.why.reason);
      return o.why;
    }
    plans.emplace(machines[a].entry, std::move(*o.plan));
  }
  FleetPlan f;
  f.base = plans.begin()->second;
  const Jobs base_jobs = jobs_of(f.base);
  std::vector<Jobs> jobs(n);
  std::vector<std::vector<double>> land_s(n), join_s(n);  // per machine and land: its time, and its turn onto the next land's
  for (std::size_t a = 0; a < n; ++a) {
    const plan::Plan& p = plans.at(machines[a].entry);
    jobs[a] = jobs_of(p);
    if (plan::inner_lands(p) != plan::inner_lands(f.base))
      return plan::Infeasible{{}, fmt::format("fleet[{}]'s plan has other inner lands than fleet[{}]'s (a turning radius or "
                                              "a speed that changes the plan's layout): give the machines the same",
                                              machines[a].entry, machines[0].entry)};
    for (const auto& [first, last] : jobs[a].ranges) {
      double t = 0.0;
      for (std::size_t i = first; i < last; ++i) t += p.ops[i].weight * models[a]->duration_s(p.ops[i]);
      land_s[a].push_back(t);
      const Operation& tail = p.ops[last - 1];
      join_s[a].push_back(tail.kind == OpKind::turn ? tail.weight * models[a]->duration_s(tail) : 0.0);
    }
    f.enter_s.push_back(static_cast<double>(a) * s.plan.fleet_entry_interval_s);
  }
  const std::size_t k = base_jobs.lands.size();
  std::vector<std::vector<std::size_t>> assigned(n);  // land indices per machine
  if (s.plan.fleet_assignment == plan::FleetAssignment::round_robin) {
    for (std::size_t l = 0; l < k; ++l) assigned[l % n].push_back(l);
  } else if (k > 0) {
    const auto cuts = balanced_cuts(land_s, join_s, f.enter_s);
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t l = cuts[a]; l < cuts[a + 1]; ++l) assigned[a].push_back(l);
  }
  // The periphery goes to the machine whose inner work is expected to end last, so that no machine
  // waits parked in a headland beside lands still being worked; the makespan is the same whoever
  // of equal machines works it (the latest end of the lands, then the periphery).
  std::size_t periphery = 0;
  std::vector<double> inner_end(n);
  for (std::size_t a = 0; a < n; ++a) {
    inner_end[a] = f.enter_s[a];
    for (std::size_t j = 0; j < assigned[a].size(); ++j) {
      const std::size_t l = assigned[a][j];
      const bool next_follows = j + 1 < assigned[a].size() && assigned[a][j + 1] == l + 1;
      inner_end[a] += land_s[a][l] - (next_follows ? 0.0 : join_s[a][l]);
    }
    if (inner_end[a] > inner_end[periphery]) periphery = a;
  }
  f.periphery_agent = static_cast<int>(periphery);
  // Each machine's and each entry's jobs, and the notes of the jobs worked.
  std::map<int, std::set<int>> lands_of;  // by entry
  for (const auto& [e, p] : plans) lands_of[e];
  for (std::size_t a = 0; a < n; ++a) {
    std::set<int> mine;
    for (std::size_t l : assigned[a]) mine.insert(jobs[a].lands[l]);
    lands_of[machines[a].entry].insert(mine.begin(), mine.end());
    const plan::Plan& p = plans.at(machines[a].entry);
    double unplowed = 0.0, twice = 0.0;
    for (const auto& note : p.unplowed) unplowed += share_m2(note, mine, a == periphery);
    for (const auto& note : p.plowed_twice) twice += share_m2(note, mine, a == periphery);
    f.unplowed_m2.push_back(unplowed);
    f.plowed_twice_m2.push_back(twice);
  }
  gather_notes(f.base, plans, lands_of, machines[periphery].entry, in.note_texts);
  f.ops.resize(n);
  f.gate.resize(n);
  f.lands.resize(n);
  for (std::size_t a = 0; a < n; ++a) {
    const plan::Plan& p = plans.at(machines[a].entry);
    // The jobs in order, as ranges of the machine's own plan; two that the plan runs one after the
    // other keep its join, others are joined by a transfer.
    std::vector<std::pair<std::size_t, std::size_t>> ranges;
    for (std::size_t l : assigned[a]) ranges.push_back(jobs[a].ranges[l]), f.lands[a].push_back(jobs[a].lands[l]);
    if (a == periphery && jobs[a].periphery < p.ops.size()) ranges.emplace_back(jobs[a].periphery, p.ops.size());
    auto& ops = f.ops[a];
    std::optional<std::size_t> gate;  // where the periphery starts, for the machine that works it
    for (std::size_t j = 0; j < ranges.size(); ++j) {
      auto [first, last] = ranges[j];
      const bool periphery_job = a == periphery && j + 1 == ranges.size() && first == jobs[a].periphery;
      const bool joined = j > 0 && ranges[j - 1].second == first;
      if (j == 0) {
        // The machine enters at its first job's own start, not at a transfer leading there.
        while (first < last && p.ops[first].kind == OpKind::transfer) ++first;
      } else if (!joined) {
        // Not the plan's own join: the last land's turn onto the next land goes, as does a
        // transfer that would have led here from elsewhere.
        if (!ops.empty() && ops.back().kind == OpKind::turn && ops.back().part == Part::inner) ops.pop_back();
        while (first < last && p.ops[first].kind == OpKind::transfer) ++first;
        if (first < last && !ops.empty()) ops.push_back(transfer(ops.back(), p.ops[first], machines[a].tractor.min_turn_radius_m));
      }
      if (periphery_job) gate = ops.size();
      ops.insert(ops.end(), p.ops.begin() + static_cast<std::ptrdiff_t>(first), p.ops.begin() + static_cast<std::ptrdiff_t>(last));
    }
    // A block that ends before the last land ends on a pass: its turn onto the next land goes.
    if (!ops.empty() && ops.back().kind == OpKind::turn && ops.back().part == Part::inner) ops.pop_back();
    for (auto& op : ops) op.agent = static_cast<int>(a);
    f.gate[a] = gate.value_or(ops.size());
  }
  return f;
}

FleetDriver::FleetDriver(const FleetPlan& plan, const std::vector<std::vector<double>>& durations_s)
    : plan_(&plan), durations_s_(&durations_s) {
  const std::size_t n = plan.ops.size();
  records_.resize(n);
  inner_left_.assign(n, 0);
  for (std::size_t a = 0; a < n; ++a) {
    records_[a].assign(plan.ops[a].size(), {});
    for (std::size_t i = 0; i < std::min(plan.gate[a], plan.ops[a].size()); ++i) ++inner_left_[a];
    if (inner_left_[a] > 0) ++machines_with_inner_;
  }
}

void FleetDriver::start(des::Simulation& sim) {
  for (std::size_t a = 0; a < plan_->ops.size(); ++a)
    if (!plan_->ops[a].empty())
      sim.schedule_at(plan_->enter_s[a], static_cast<int>(a), "op_start", 0,
                      [this, a32 = static_cast<std::uint32_t>(a)](des::Simulation& k) { op_start(k, a32, 0); });
}

void FleetDriver::op_start(des::Simulation& k, std::uint32_t a, std::uint32_t i) {
  fired(k.now());
  if (i == plan_->gate[a] && machines_with_inner_ > 0) {
    // Held: the periphery borders every land, and some are not done.
    waits_.push_back({static_cast<int>(a), i, k.now(), k.now(), "the headlands or ring border every land: waits until all are done"});
    waiting_ = static_cast<int>(a);
    return;
  }
  started_.emplace_back(static_cast<int>(a), i);
  OperationRecord& rec = records_[a][i];
  rec.start_s = k.now();
  rec.agent = static_cast<int>(a);
  rec.duration_s = (*durations_s_)[a][i];
  k.schedule(rec.duration_s, static_cast<int>(a), "op_end", static_cast<std::int64_t>(i),
             [this, a, i](des::Simulation& k2) { op_end(k2, a, i); });
}

void FleetDriver::op_end(des::Simulation& k, std::uint32_t a, std::uint32_t i) {
  fired(k.now());
  records_[a][i].end_s = k.now();
  end_s_ = std::max(end_s_, k.now());
  if (i < plan_->gate[a] && --inner_left_[a] == 0 && --machines_with_inner_ == 0 && waiting_ >= 0) {
    // Every land is done: the machine held at its gate goes on now.
    const auto w = static_cast<std::uint32_t>(waiting_);
    waits_.back().end_s = k.now();
    waiting_ = -1;
    k.schedule(0.0, static_cast<int>(w), "wait_end", static_cast<std::int64_t>(plan_->gate[w]),
               [this, w](des::Simulation& k2) { op_start(k2, w, static_cast<std::uint32_t>(plan_->gate[w])); });
  }
  if (i + 1 < plan_->ops[a].size())
    k.schedule(0.0, static_cast<int>(a), "op_start", static_cast<std::int64_t>(i + 1),
               [this, a, i](des::Simulation& k2) { op_start(k2, a, i + 1); });
}

namespace {

/// Where a machine is at time t along its records: its pose, or none before it entered or after
/// it left.
std::optional<path::Pose> pose_at(const std::vector<Operation>& ops, const std::vector<OperationRecord>& recs, double t) {
  if (ops.empty() || t < recs.front().start_s || t > recs.back().end_s) return std::nullopt;
  // The operation under way at t (or, held between two, the pose where the earlier one ended).
  const auto it = std::upper_bound(recs.begin(), recs.end(), t, [](double x, const OperationRecord& r) { return x < r.start_s; });
  const std::size_t i = static_cast<std::size_t>(it - recs.begin()) - 1;
  const Operation& op = ops[i];
  const OperationRecord& r = recs[i];
  if (t >= r.end_s || op.path.segments().empty()) return t >= r.end_s ? end_pose(op) : start_pose(op);
  const double u = r.duration_s > 0 ? (t - r.start_s) / r.duration_s : 1.0;
  return op.path.at(u * op.path.length_m());
}

}  // namespace

SeparationReport check_separation(const FleetPlan& plan, const std::vector<std::vector<OperationRecord>>& records,
                                  const std::vector<scenario::Machine>& machines, double step_m) {
  SeparationReport out;
  out.checked = true;
  const std::size_t n = plan.ops.size();
  if (n < 2) return out;
  std::vector<vehicle::Footprint> feet;
  std::vector<double> radius(n, 0.0);  // the footprint's reach from its reference point
  for (std::size_t a = 0; a < n; ++a) {
    feet.push_back(vehicle::make_footprint(machines[a].tractor, machines[a].implement));
    for (const auto& part : feet[a].parts)
      for (const auto& v : part) radius[a] = std::max(radius[a], v.norm());
  }
  // The instants: every start and end, and every step_m of path within each operation.
  std::vector<double> times;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t i = 0; i < plan.ops[a].size(); ++i) {
      const auto& r = records[a][i];
      times.push_back(r.start_s);
      times.push_back(r.end_s);
      const double length = plan.ops[a][i].path.length_m();
      const auto steps = static_cast<std::size_t>(std::ceil(length / step_m));
      for (std::size_t k = 1; k < steps && r.duration_s > 0; ++k) times.push_back(r.start_s + r.duration_s * static_cast<double>(k) / static_cast<double>(steps));
    }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  for (const double t : times) {
    std::vector<std::optional<path::Pose>> at(n);
    for (std::size_t a = 0; a < n; ++a) at[a] = pose_at(plan.ops[a], records[a], t);
    bool together = false;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b) {
        if (!at[a] || !at[b]) continue;
        together = true;
        const double centres = (at[a]->p - at[b]->p).norm();
        double d = centres - radius[a] - radius[b];  // a lower bound of the gap
        if (d <= 0.0 || !out.min_distance_m || d < *out.min_distance_m) {
          d = check::footprint_gap(feet[a], *at[a], feet[b], *at[b]);
        }
        if (d <= 0.0) ++out.overlapping;
        if (!out.min_distance_m || d < *out.min_distance_m) out.min_distance_m = d, out.at_s = t, out.agent_a = static_cast<int>(a), out.agent_b = static_cast<int>(b);
      }
    if (together) ++out.samples;
  }
  return out;
}

}  // namespace tillsim::run
