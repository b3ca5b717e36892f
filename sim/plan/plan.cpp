// Plans are built from the field's geometry: the inner block in lands by the inner pattern, then
// the periphery by the peripheral method, through the planner of the accounting. The closed forms
// are what plans are checked against, never what they are built from.
#include "tillsim/plan/plan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "planner_base.hpp"
#include "tillsim/field/narrow.hpp"
#include "tillsim/plan/method.hpp"
#include "tillsim/timing/time_model.hpp"

namespace tillsim::plan {

using core::Subject;
using route::OpKind;
using route::Operation;

std::string_view Plan::method_name() const { return method ? method->name() : std::string_view("?"); }

namespace {

/// What a rotary tiller cannot do: work with reverse-plowing runs. It is lifted for every
/// manoeuvre and never driven backwards engaged, so plans that finish pieces with reverse runs are
/// a plow's (docs/design.md, the rotary tiller).
std::optional<Infeasible> rotary_rule(const PlanInput& in, const Plan& p) {
  if (!vehicle::is_rotary(in.implement)) return std::nullopt;
  const auto it = std::find_if(p.ops.begin(), p.ops.end(), [](const Operation& op) { return op.kind == OpKind::reverse; });
  if (it == p.ops.end()) return std::nullopt;
  const char* where = it->part == route::Part::ring_corner ? "the ring's corners"
                      : it->part == route::Part::back_half ? "the headland halves"
                                                           : "the headland corners";
  return Infeasible{Subject::of(&PlanDef::peripheral),
                    fmt::format("the {} method works {} with reverse-plowing runs, which tillsim refuses for a rotary "
                                "tiller (a rotary works forward only); semi_continuous has none",
                                p.method_name(), where)};
}

/// A member of the time-model section (some come from its base, analytic::MeasuredTimes).
template <class Base, class T>
Subject time_model(T Base::*m) {
  return Subject::member<timing::TimeModelDef>(m);
}

/// The setting whose value sets an operation's time under the paper model.
Subject duration_subject(const Operation& op) {
  using timing::TimeModelDef;
  switch (op.kind) {
    case OpKind::work: return Subject::of(&vehicle::ImplementDef::speed_m_s);
    case OpKind::turn:
      switch (op.turn_type.value_or(turn::TurnType::u)) {
        case turn::TurnType::u: return time_model(&TimeModelDef::turn_u);
        case turn::TurnType::omega: return time_model(&TimeModelDef::turn_omega);
        case turn::TurnType::figure8: return time_model(&TimeModelDef::turn_figure8);
        case turn::TurnType::v: return time_model(&TimeModelDef::turn_v);
        default: return Subject::of(&PlanDef::turn_policy);  // a type the paper never measured
      }
    case OpKind::reverse: return time_model(&TimeModelDef::reverse_run);
    case OpKind::corner: return time_model(&TimeModelDef::corner);
    case OpKind::arc: return time_model(&TimeModelDef::arc_speed_m_s);
    case OpKind::transfer: return time_model(&TimeModelDef::transfer_speed_m_s);
  }
  return time_model(&TimeModelDef::kind);
}

/// An operation's mirror image in the line x = W/2: headings h → π − h, every turn the other way.
void mirror_x(Operation& op, double W) {
  auto heading = [](double h) { return std::remainder(std::numbers::pi - h, 2 * std::numbers::pi); };
  auto point = [W](Eigen::Vector2d p) { return Eigen::Vector2d(W - p.x(), p.y()); };
  op.start = point(op.start);
  op.end = point(op.end);
  op.heading_rad = heading(op.heading_rad);
  const path::Pose s = op.path.start();
  op.path = path::replayed(op.path, {point(s.p), heading(s.heading_rad)}, true);
}

/// The most of the field a complete plan of a field of another shape may leave unplowed beyond
/// what placing the machine leaves (as on a rectangle): its planner measures what its strips do not
/// cover (rounding at slanted ends and at corners); more is a gap in the plan, which makes it
/// incomplete.
constexpr double kMaxUnplowedShare = 0.01;

/// A polygon's plan whose coverage gap is more than kMaxUnplowedShare of the field is incomplete,
/// with the reason: `best` then passes it over, and the summary says why.
void check_unplowed(const PlanInput& in, Plan& plan) {
  if (!field::is_polygon(in.field) || !in.coverage || !plan.incomplete.empty() || !(plan.field_area_m2 > 0)) return;
  const double gap_m2 = plan.coverage_gap_m2;
  if (gap_m2 <= kMaxUnplowedShare * plan.field_area_m2) return;
  double left_m2 = 0.0;
  for (const AreaNote& n : plan.unplowed) left_m2 += n.area_m2;
  const auto largest = std::max_element(plan.unplowed.begin(), plan.unplowed.end(),
                                        [](const AreaNote& a, const AreaNote& b) { return a.area_m2 < b.area_m2; });
  plan.incomplete = fmt::format("leaves {:.2f} m² of the field's {:.2f} m² unplowed ({:.1f} %), {:.2f} m² ({:.1f} %) of it where no "
                                "strip reaches, more than the {:g} % beyond what placing the machine leaves that a complete plan of "
                                "a field of another shape than the rectangle may leave{}",
                                left_m2, plan.field_area_m2, 100 * left_m2 / plan.field_area_m2, gap_m2,
                                100 * gap_m2 / plan.field_area_m2, 100 * kMaxUnplowedShare,
                                largest == plan.unplowed.end() || largest->reason.empty() ? "" : ": " + largest->reason);
}

/// Where the boundary is narrower than the implement (field::narrow_part) or turns back sharply
/// (field::sharpest_corner), as the problem of the key that gave it, its points named as they were
/// given (a file's in its CRS). (A parametric shape's corners and sides are held by its keys' ranges.)
std::optional<core::Problem> narrow_problem(const PlanInput& in) {
  const field::FieldDef& f = in.field;
  if (f.boundary_m.empty()) return std::nullopt;
  const field::Polygon& v = f.boundary_m;
  const double b = in.implement.width_m;
  const auto point = [&](const Eigen::Vector2d& p) {
    return fmt::format("({:.3f}, {:.3f})", p.x() + f.boundary_origin_m.x(), p.y() + f.boundary_origin_m.y());
  };
  const std::string in_crs = f.boundary_crs.empty() ? "" : fmt::format(" (in {})", f.boundary_crs);
  const Subject subject = Subject::of(&field::FieldDef::boundary_m);
  const char* const what = "the boundary";
  const char* const cannot = "that the implement cannot enter or work and that no plan can be laid round";
  if (const auto c = field::sharpest_corner(v, field::kMinCornerDeg))
    return core::Problem{subject, fmt::format("{} has a corner of {:.3g}° at vertex {} {}{}: a {} sharper than {:.1f}° {}; give it a "
                                              "wider corner or leave it out of the boundary",
                                              what, c->angle_deg, c->vertex, point(v[c->vertex]), in_crs, c->notch ? "notch" : "spike",
                                              field::kMinCornerDeg, cannot)};
  const auto part = field::narrow_part(v, b, field::kNarrowAlongWidths * b);
  if (!part) return std::nullopt;
  const auto where = [&](std::optional<std::size_t> vertex, std::size_t edge, const Eigen::Vector2d& p) {
    return vertex ? fmt::format("vertex {} {}", *vertex, point(p)) : fmt::format("edge {} at {}", edge, point(p));
  };
  return core::Problem{subject, fmt::format("{} is narrower than the implement (implement.width_m = {:g} m) between {} and {}{}: "
                                            "{:.3g} m apart, and {:.4g} m apart along the boundary: a slit, notch or spike {}; "
                                            "widen it to the implement's width or leave it out of the boundary",
                                            what, b, where(part->vertex_a, part->edge_a, part->at_a),
                                            where(part->vertex_b, part->edge_b, part->at_b), in_crs, part->gap_m, part->along_m,
                                            cannot)};
}

/// How far beyond the field's bounding box a plan's operations may lie: a turn or transfer at a
/// bund swings out by about its radius and the machine's length past the headland, and nothing
/// a planner lays should come near this; beyond it a coordinate is a planner's bug (a lap's corner
/// taken where two lines that are nearly parallel meet), never a plan.
double plan_reach_m(const PlanInput& in) {
  const double machine_m = in.tractor.length_m + in.implement.hitch_offset_m + in.implement.length_m;
  return 100.0 + 4 * (in.tractor.min_turn_radius_m + machine_m) + 2 * in.field.headland_m;
}

}  // namespace

void check_plan_extent(const PlanInput& in, const Plan& plan) {
  const field::Rect box = field::extent(in.field);
  const double reach = plan_reach_m(in);
  const auto outside = [&](const Eigen::Vector2d& p) {
    return !(p.x() >= box.x0 - reach && p.x() <= box.x1 + reach && p.y() >= box.y0 - reach && p.y() <= box.y1 + reach);
  };
  for (std::size_t i = 0; i < plan.ops.size(); ++i) {
    const Operation& op = plan.ops[i];
    for (const Eigen::Vector2d& p : {op.start, op.end})
      if (outside(p))
        throw std::logic_error(fmt::format(
            "internal error: the {} plan puts operation #{} ({}) at ({:.6g}, {:.6g}) in the field frame, more than {:g} m "
            "outside the field's {:g} m × {:g} m: a planner's bug, not a plan (please report it with the scenario)",
            plan.method_name(), i, route::label(op), p.x(), p.y(), reach, box.width(), box.height()));
  }
}

std::uint64_t poses_tested_on_this_thread() { return detail::poses_tested(); }

Outcome build_plan(const PlanInput& in, const PeripheralMethod& method, const timing::TimeModel& model) {
  Outcome out;
  const InnerPattern* pattern = find_inner_pattern(in.plan.inner_pattern);
  if (!pattern) {
    out.why = {Subject::of(&PlanDef::inner_pattern), fmt::format("unknown inner pattern '{}'", in.plan.inner_pattern)};
    return out;
  }
  // A cut offset to the left is the mirror image of one offset to the right: the mirrored machine
  // is planned (its ring worked with the bund on the cut's side, so that the implement reaches
  // it, and the tractor's wider side away from it) and its plan mirrored back in x = W/2.
  const bool mirror = in.accounting == Accounting::discrete && in.implement.lateral_offset_m < 0 && !field::is_polygon(in.field);
  PlanInput mirrored_in;
  if (mirror) {
    mirrored_in = in, mirrored_in.implement.lateral_offset_m = -in.implement.lateral_offset_m;
    mirrored_in.stop_if_leaves = nullptr;  // it would see the operations before they are mirrored back
  }
  const PlanInput& use = mirror ? mirrored_in : in;
  Plan plan;
  plan.method = &method;
  plan.accounting = in.accounting;
  plan.field_area_m2 = field::area_m2(in.field);
  plan.passes_per_section = passes_per_section(in);
  if (field::is_polygon(in.field) && method.name() == "mixed" && in.plan.mixed_headland_strips == 1) {
    out.why = {Subject::of(&PlanDef::mixed_headland_strips),
               "1 is the paper's accounting of its rectangle's two end headlands; on a field of another shape the mixed "
               "method works every headland band (2)"};
    return out;
  }
  if (field::is_polygon(in.field) && in.accounting != Accounting::discrete) {
    out.why = {Subject::of(&field::FieldDef::shape),
               "fractional accounting counts the closed form's rectangle; a field of another shape is planned "
               "with discrete accounting"};
    return out;
  }
  try {
    const auto planner = detail::make_planner(use, plan, model, *pattern, method);
    if (mirror) planner->plan_mirrored();
    planner->inner_block(method.inner_block());
    method.plan_periphery(*planner);
    planner->finish();
  } catch (const detail::PlanStop& stop) {
    out.why = stop.why;
    return out;
  } catch (const detail::PlanLeaves&) {
    // The operations up to the first that leaves, as the whole plan has them.
    plan.stopped_leaving = true;
    out.plan = std::move(plan);
    return out;
  }
  if (mirror)
    for (Operation& op : plan.ops) mirror_x(op, in.field.width_m);
  if (auto why = rotary_rule(in, plan)) {
    out.why = std::move(*why);
    return out;
  }
  check_plan_extent(in, plan);
  check_unplowed(in, plan);
  out.plan = std::move(plan);
  return out;
}

namespace {

/// A polygon's estimated operations, `lines` lines of passes across it and `laps` of its headland:
/// a transfer too where a line of passes is cut in pieces, and every side's run, corner and
/// reverse runs at its ends in each lap.
double polygon_operations(double lines, double vertices, double laps) { return 3 * lines + (4 * vertices + 16) * laps + 16; }

/// Its work: each line of passes is cut against the whole boundary (GEOS), in the plan and again
/// for the reach of its cut; kVertexVisitsPerOperation such vertex visits take what an operation does.
double polygon_work(double lines, double vertices, double laps) {
  return polygon_operations(lines, vertices, laps) + lines * vertices / kVertexVisitsPerOperation;
}

}  // namespace

double estimated_operations(const PlanInput& in) {
  const double b = in.implement.width_m;
  // Inner passes and their turns across the field; each headland strip of every method is worked by
  // at most 4 passes, 4 corners or turns and their reverse runs and transfers in a lap.
  if (!field::is_polygon(in.field)) return 2 * std::ceil(in.field.width_m / b) + 16 * std::ceil(in.field.headland_m / b) + 16;
  return polygon_operations(std::ceil(field::extent(in.field).width() / b), static_cast<double>(in.field.framed_m.size()),
                            std::ceil(in.field.headland_m / b));
}

double estimated_plan_work(const PlanInput& in) {
  if (!field::is_polygon(in.field)) return estimated_operations(in);
  const double b = in.implement.width_m;
  return polygon_work(std::ceil(field::extent(in.field).width() / b), static_cast<double>(in.field.framed_m.size()),
                      std::ceil(in.field.headland_m / b));
}

double estimated_angle_search_work(const PlanInput& in, std::size_t methods) {
  // At any angle the field is at most its bounding box's diagonal across, and a polygon of the
  // boundary's vertices (its rectangle too, turned off its sides).
  const field::Polygon& v = in.field.boundary_m.empty() ? in.field.framed_m : in.field.boundary_m;
  Eigen::Vector2d lo = v.empty() ? Eigen::Vector2d::Zero() : v.front(), hi = lo;
  for (const auto& p : v) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double b = in.implement.width_m;
  const double per_plan = polygon_work(std::ceil((hi - lo).norm() / b), static_cast<double>(v.size()), std::ceil(in.field.headland_m / b));
  // Each angle is checked (every candidate's plan built once) and then run (built again).
  return kDrivingAnglesTried * 2.0 * static_cast<double>(methods) * per_plan;
}

int passes_per_section(const PlanInput& in) {
  return std::max(1, static_cast<int>(std::lround(in.plan.section_m / in.implement.width_m)));
}

std::vector<int> pass_order(int passes, int per_section, std::string_view pattern) {
  std::vector<int> out;
  const InnerPattern* p = find_inner_pattern(pattern);
  if (!p) return out;
  for (const auto& [slot, land] : p->order(passes, per_section)) out.push_back(slot);
  return out;
}

std::vector<core::Problem> check_geometry(const PlanInput& in) {
  using field::FieldDef;
  std::vector<core::Problem> out;
  const double b = in.implement.width_m, l = in.field.headland_m;
  if (l < b)
    out.push_back({Subject::of(&FieldDef::headland_m), fmt::format("must be ≥ implement.width_m = {:g} m (got {:g})", b, l)});
  // (A polygon's planner says where its headlands leave no room.) A boundary that is its frame's
  // rectangle has no width_m or length_m of its own: the boundary is to blame.
  const bool polygon = field::is_polygon(in.field), given = !in.field.boundary_m.empty();
  // A boundary is framed (scenario::derive) once its own checks pass; until then it has no sides.
  const bool framed = polygon || !in.field.side_names.empty();
  if (given) {
    if (framed && !polygon && std::min(in.field.width_m, in.field.length_m) - 2 * l < b - 1e-9)
      out.push_back({Subject::of(&FieldDef::boundary_m),
                     fmt::format("the boundary is a {:g} m × {:g} m rectangle (passes along {:g}°): both sides must be ≥ "
                                 "2·field.headland_m + implement.width_m = {:g} m",
                                 in.field.width_m, in.field.length_m, in.field.frame.driving_angle_deg, 2 * l + b)});
  } else if (!polygon) {
    for (const auto& [subject, side] : {std::pair{Subject::of(&FieldDef::width_m), in.field.width_m},
                                        std::pair{Subject::of(&FieldDef::length_m), in.field.length_m}})
      if (side - 2 * l < b - 1e-9)
        out.push_back({subject, fmt::format("must be ≥ 2·field.headland_m + implement.width_m = {:g} m (got {:g})", 2 * l + b, side)});
  }
  if (polygon)  // (a rectangle is no narrower than W − 2l ≥ b allows)
    if (auto narrow = narrow_problem(in)) out.push_back(std::move(*narrow));
  if (in.plan.section_m < b - 1e-9)
    out.push_back({Subject::of(&PlanDef::section_m), fmt::format("must be ≥ implement.width_m = {:g} m (got {:g})", b, in.plan.section_m)});
  if (in.plan.mixed_headland_strips != 1 && in.plan.mixed_headland_strips != 2)
    out.push_back({Subject::of(&PlanDef::mixed_headland_strips), fmt::format("must be 1 or 2 (got {})", in.plan.mixed_headland_strips)});
  // A bound on the plan's size (memory, time), before any plan is built. A polygon's operations
  // and work grow with its vertices: where they are the larger part, the boundary is to blame.
  const double n = estimated_operations(in), work = estimated_plan_work(in);
  const double vertices = static_cast<double>(in.field.framed_m.size()), laps = std::ceil(l / b);
  const double lines = std::ceil(field::extent(in.field).width() / b);
  const Subject boundary = given ? Subject::of(&FieldDef::boundary_m) : Subject::of(&FieldDef::shape);
  if (n > static_cast<double>(kMaxOperations)) {
    if (polygon && 4 * vertices * laps > n / 2)
      out.push_back({boundary, fmt::format("has {:g} vertices: {:g} laps of the headland (field.headland_m = {:g} m in {:g} m strips) "
                                           "along every side give about {:.3g} operations per plan; a plan holds at most {}: "
                                           "simplify the boundary to at most {:g} vertices, or use a wider implement or a "
                                           "narrower headland",
                                           vertices, laps, l, b, n, kMaxOperations,
                                           std::max(3.0, std::floor((static_cast<double>(kMaxOperations) - (n - 4 * vertices * laps)) / (4 * laps))))});
    else
      out.push_back({Subject::of(&vehicle::ImplementDef::width_m),
                     fmt::format("gives about {:.3g} operations per plan ({:g} m passes across a {:g} m × {:g} m field with {:g} m "
                                 "headlands); a plan holds at most {}: use a wider implement or a smaller field",
                                 n, b, in.field.width_m, in.field.length_m, l, kMaxOperations)});
  } else if (work > kMaxPlanWork) {
    out.push_back({boundary, fmt::format("has {:g} vertices, and {:g} lines of passes ({:g} m across in {:g} m passes) are cut against "
                                         "all of them: planning the field is about {:.3g} operations' work per method, more than the "
                                         "{:.3g} a plan may take; simplify the boundary to at most {:g} vertices, or use a wider "
                                         "implement",
                                         vertices, lines, field::extent(in.field).width(), b, work, kMaxPlanWork,
                                         std::max(3.0, std::floor((kMaxPlanWork - n) * kVertexVisitsPerOperation / lines)))});
  }
  if (in.tractor.rear_overhang_m >= in.tractor.length_m)
    out.push_back({Subject::of(&vehicle::TractorDef::rear_overhang_m),
                   fmt::format("must be less than tractor.length_m ({:g} m), got {:g} m", in.tractor.length_m, in.tractor.rear_overhang_m)});
  return out;
}

std::vector<core::Problem> check(const PlanInput& in, const timing::TimeModel& model) {
  std::vector<core::Problem> out = check_geometry(in);
  return out.empty() ? check_methods(in, model) : out;
}

std::vector<core::Problem> check_methods(const PlanInput& given, const timing::TimeModel& model) {
  std::vector<core::Problem> out;
  for (auto& p : check_methods(std::vector<PlanInput>{given}, {&model})) out.push_back(std::move(p.problem));
  return out;
}

std::vector<MachineProblem> check_methods(const std::vector<PlanInput>& machines, const std::vector<const timing::TimeModel*>& models) {
  // Whatever stops a plan from being built or timed: try it, keeping of the plan only what its
  // times need (the paths when the model reads them), as a sweep does, and not its coverage.
  std::vector<PlanInput> ins = machines;
  for (std::size_t i = 0; i < ins.size(); ++i) {
    ins[i].paths = models[i]->needs_paths();
    ins[i].transfer_lengths = ins[i].paths || models[i]->reads_transfer_length();
    ins[i].note_texts = false;
    ins[i].coverage = false;
  }
  const PlanDef& plan = ins.front().plan;
  const bool best = plan.peripheral == kBest;
  std::vector<const PeripheralMethod*> candidates;
  if (best) {
    candidates = methods();
  } else if (const PeripheralMethod* m = find_method(plan.peripheral)) {
    candidates = {m};
  } else {
    return {{0, {Subject::of(&PlanDef::peripheral), fmt::format("unknown peripheral method '{}'", plan.peripheral)}}};
  }
  std::vector<MachineProblem> failures, bad_times;
  for (const PeripheralMethod* m : candidates) {
    std::optional<std::vector<int>> lands;
    for (std::size_t i = 0; i < ins.size(); ++i) {
      const Outcome o = build_plan(ins[i], *m, *models[i]);
      if (!o.ok()) {
        failures.push_back({i, {o.why.subject, candidates.size() > 1 ? fmt::format("{}: {}", m->name(), o.why.reason) : o.why.reason}});
        break;
      }
      // Every operation must take a finite, non-negative time under the model (a fitted line can go
      // negative at large intervals). Unlike an infeasible method, `best` cannot skip this.
      for (const Operation& op : o.plan->ops) {
        const double d = models[i]->duration_s(op);
        if (std::isfinite(d) && d >= 0.0) continue;
        const std::string what = op.kind == OpKind::turn || op.kind == OpKind::corner
                                     ? fmt::format("{} at x = {:g} m", name(op.kind), op.paper.interval_or_length(op.kind))
                                     : fmt::format("{} of {:g} m", name(op.kind), op.paper.length_m);
        const MachineProblem problem{i, {duration_subject(op), fmt::format("gives {:.4g} s for a {}; every time must be finite and ≥ 0", d, what)}};
        if (std::none_of(bad_times.begin(), bad_times.end(),
                         [&](const auto& b2) { return b2.machine == i && b2.problem.subject == problem.problem.subject; }))
          bad_times.push_back(problem);
      }
      auto these = inner_lands(*o.plan);
      if (lands && these != *lands) {
        const std::string why = "its plan has other inner lands than the first machine's (a turning radius or a speed that "
                                "changes the plan's layout): give the machines the same";
        failures.push_back({i, {{}, candidates.size() > 1 ? fmt::format("{}: {}", m->name(), why) : why}});
        break;
      }
      lands = std::move(these);
    }
  }
  if (!bad_times.empty()) return bad_times;
  if (failures.size() == candidates.size()) return failures;  // `best` needs one method that works
  return {};
}

std::vector<int> inner_lands(const Plan& p) {
  std::vector<int> lands;
  for (const Operation& op : p.ops) {
    if (op.part != route::Part::inner) break;
    if (lands.empty() || lands.back() != op.section) lands.push_back(op.section);
  }
  return lands;
}

}  // namespace tillsim::plan
