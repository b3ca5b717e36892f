// Plans are built from the field's geometry: the inner block in lands, then the periphery by the
// operation sequence of plowing-model.md §10.2-§10.3. The closed forms are what plans are checked
// against, never what they are built from.
#include "tillsim/plan/plan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "tillsim/timing/time_model.hpp"
#include "tillsim/turn/turn_path.hpp"

namespace tillsim::plan {

const char* name(OpKind k) {
  static constexpr std::array<const char*, kOpKinds> names{"work", "turn", "reverse", "corner", "arc", "transfer"};
  return names[static_cast<int>(k)];
}

const char* name(Part p) {
  switch (p) {
    case Part::inner: return "inner";
    case Part::headland_strip: return "headland_strip";
    case Part::headland_corner: return "headland_corner";
    case Part::back_half: return "back_half";
    case Part::ring: return "ring";
    case Part::ring_corner: return "ring_corner";
  }
  return "?";
}

namespace {

constexpr double kPi = std::numbers::pi;
using Eigen::Vector2d;

/// An impossible plan, with the scenario key to blame.
class PlanError : public std::invalid_argument {
 public:
  PlanError(std::string key, const std::string& message) : std::invalid_argument(message), key_(std::move(key)) {}
  [[nodiscard]] const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// (slot, land) in working order.
std::vector<std::pair<int, int>> order_with_lands(int passes, int n, InnerPattern pattern) {
  std::vector<std::pair<int, int>> out;
  out.reserve(passes);
  // Gathering lands of even n end at their high edge, so the next land lies above; odd n end at
  // the low edge, so the block is swept downwards from its high end. Casting always ends mid-land.
  const bool upwards = pattern == InnerPattern::casting || n % 2 == 0 || passes <= n;
  for (int land = 0; land * n < passes; ++land) {
    const int lo = upwards ? land * n : std::max(0, passes - (land + 1) * n);
    const int hi = upwards ? std::min(passes, lo + n) : passes - land * n;
    const int m = hi - lo;
    if (pattern == InnerPattern::gathering) {
      const int c = (m - 1) / 2;  // centre slot, then c+1, c−1, c+2, …: every turn clockwise
      out.emplace_back(lo + c, land);
      for (int k = 1; k < m; ++k) {
        if (c + k < m) out.emplace_back(lo + c + k, land);
        if (c - k >= 0) out.emplace_back(lo + c - k, land);
      }
    } else {
      for (int i = 0, j = m - 1; i <= j; ++i, --j) {  // 0, m−1, 1, m−2, …
        out.emplace_back(lo + i, land);
        if (i != j) out.emplace_back(lo + j, land);
      }
    }
  }
  return out;
}

/// Nodes and weights of 3-point Gauss-Legendre on [a, b]: exact for the paper's linear turn times.
std::array<std::pair<double, double>, 3> gauss3(double a, double b) {
  const double h = 0.5 * (b - a), m = 0.5 * (a + b), s = std::sqrt(0.6);
  return {{{m - h * s, h * 5.0 / 9.0}, {m, h * 8.0 / 9.0}, {m + h * s, h * 5.0 / 9.0}}};
}

class Builder {
 public:
  Builder(const PlanInput& in, Peripheral method, const timing::TimeModel& model)
      : in_(in),
        pricer_{std::string(model.name()), [&model](turn::TurnType t, double x) { return model.turn_s(t, x); }},
        b_(in.implement.width_m),
        r_(in.tractor.min_turn_radius_m),
        round_up_(in.plan.pass_rounding == PassRounding::ceil), n_(passes_per_section(in)), paths_(in.paths) {
    const auto policy = turn::TurnPolicy::from_name(in.plan.turn_policy);
    if (!policy) throw PlanError("plan.turn_policy", fmt::format("unknown turn policy '{}'", in.plan.turn_policy));
    policy_ = *policy;
    plan_.method = method;
    plan_.accounting = in.accounting;
    plan_.field_area_m2 = in.field.width_m * in.field.length_m;
    plan_.passes_per_section = n_;
  }

  Plan build() {
    const double W = in_.field.width_m, L = in_.field.length_m, l = in_.field.headland_m;
    const bool ring = plan_.method == Peripheral::semi_continuous || plan_.method == Peripheral::continuous;
    const field::Rect inner = ring ? field::Rect{l, l, W - l, L - l} : field::Rect{0, l, W, L - l};
    const bool fractional = in_.accounting == Accounting::fractional;
    fractional ? fractional_block(inner, true, n_ * b_, Part::inner, 0) : discrete_block(inner, true, n_, Part::inner, 0);
    if (!fractional) plan_.inner_passes = field::strip_count(inner.width(), b_, round_up_);
    switch (plan_.method) {
      case Peripheral::mixed: mixed(); break;
      case Peripheral::back: back(); break;
      case Peripheral::semi_continuous: semi_continuous(); break;
      case Peripheral::continuous: continuous(); break;
      case Peripheral::best: throw std::logic_error("build_plan: resolve `best` first");
    }
    // A rotary tiller is lifted for every manoeuvre and never driven backwards engaged (issue #8):
    // plans that finish pieces with reverse-plowing runs are a plow's (docs/design.md §Rotary tiller).
    if (vehicle::is_rotary(in_.implement))
      if (const auto it = std::find_if(plan_.ops.begin(), plan_.ops.end(), [](const Operation& op) { return op.kind == OpKind::reverse; });
          it != plan_.ops.end())
        throw PlanError("plan.peripheral",
                        fmt::format("the {} method works {} with reverse-plowing runs, which tillsim refuses for a rotary "
                                    "tiller (issue #8's rule: a rotary works forward only); semi_continuous has none",
                                    name(plan_.method), it->part == Part::ring_corner ? "the ring's corners"
                                                        : it->part == Part::back_half ? "the headland halves"
                                                                                      : "the headland corners"));
    return std::move(plan_);
  }

 private:
  // ---- operations ----

  /// An operation with the fields every kind has.
  static Operation make(OpKind kind, Part part, Vector2d from, Vector2d to, double heading, double weight = 1.0,
                        int section = 0, int lap = 0) {
    Operation op;
    op.kind = kind;
    op.part = part;
    op.start = from;
    op.end = to;
    op.heading_rad = heading;
    op.weight = weight;
    op.section = section;
    op.lap = lap;
    return op;
  }

  static double direction_of(Vector2d from, Vector2d to) { return std::atan2(to.y() - from.y(), to.x() - from.x()); }

  /// Appends an operation; in a discrete plan a transfer (the shortest forward path, plow lifted)
  /// first joins it to where the tractor is, in position and heading. The tractor is tracked by the
  /// operation's nominal poses (start and heading, end and `end_heading`, by default the heading),
  /// not by its path, so a plan without paths (PlanInput::paths false) is the same plan.
  void add(Operation op, std::optional<double> end_heading = std::nullopt) {
    const path::Pose start{op.start, op.heading_rad};
    if (has_pos_ && in_.accounting == Accounting::discrete &&
        ((start.p - pos_.p).norm() > 1e-9 || std::abs(path::angle_diff(start.heading_rad, pos_.heading_rad)) > 1e-9)) {
      Operation t = make(OpKind::transfer, op.part, pos_.p, start.p, pos_.heading_rad);
      if (paths_ || in_.transfer_lengths) {
        t.path = path::transfer(pos_, start, r_);
        t.length_m = t.path.length_m();
      }
      plan_.ops.push_back(std::move(t));
    }
    pos_ = {op.end, end_heading.value_or(op.heading_rad)};
    has_pos_ = true;
    // check_geometry's estimate keeps plans far below this; the cap is what bounds memory regardless.
    if (plan_.ops.size() + 1 >= kMaxOperations)
      throw PlanError("implement.width_m", fmt::format("the plan needs more than {} operations", kMaxOperations));
    plan_.ops.push_back(std::move(op));
  }

  void add_turn(Vector2d from, Vector2d to, double heading, double interval, Part part, int section, double weight) {
    std::string why;
    const auto type = policy_.choose(interval, r_, pricer_, &why);
    if (!type) throw PlanError("plan.turn_policy", fmt::format("turn policy '{}' cannot turn here: {}", policy_.name(), why));
    Operation t = make(OpKind::turn, part, from, to, heading, weight, section);
    t.interval_m = interval;
    t.turn_type = type;
    // The next pass starts `interval` to the side where `to` lies (a fractional plan's nodes sit in place).
    const Vector2d left(-std::sin(heading), std::cos(heading));
    const double side = (to - from).dot(left) < 0 ? -1.0 : 1.0;
    const path::Pose exit{from, heading}, entry{from + side * interval * left, heading + kPi};
    if (paths_) t.path = *turn::turn_path(*type, r_, exit, entry);  // the policy checked the domain
    t.end = entry.p;
    add(std::move(t), entry.heading_rad);
  }

  Operation work(Vector2d from, Vector2d to, double width, Part part, int section, int lap, double weight = 1.0) {
    Operation w = make(OpKind::work, part, from, to, direction_of(from, to), weight, section, lap);
    w.length_m = (to - from).norm();
    w.worked_width_m = width;
    if (paths_) w.path = path::Path({from, w.heading_rad}).straight(w.length_m, path::Drive::forward, true);
    return w;
  }

  /// A reverse-plowing run at `at`, facing `heading` away from the bund: reverse `length`, plow back.
  void reverse_run(Vector2d at, double heading, double length, double width, Part part, int section, double weight) {
    Operation r = make(OpKind::reverse, part, at, at, heading, weight, section);
    r.length_m = length;
    r.worked_width_m = width;
    if (paths_)
      r.path = path::Path({at, heading}).straight(length, path::Drive::reverse).straight(length, path::Drive::forward, true);
    add(std::move(r));
  }

  /// Centre of strip j (0-based) of a band `extent` wide cut in strips of b from its outer edge:
  /// (j + ½)b, or the middle of the last strip where it is clipped to the band.
  double strip_centre(int j, double extent) const {
    const double lo = j * b_;
    return lo + std::min(b_, std::max(0.0, extent - lo)) / 2;
  }

  /// Records (and returns) the area that `strips` passes of b leave of a band `extent` wide.
  double note_gap(double extent, int strips, double along, const char* what) {
    const double gap = (extent - strips * b_) * along;
    if (gap <= 1e-9) return 0.0;
    plan_.unplowed.push_back({gap, fmt::format("{}: {} passes of {:g} m leave {:.3f} m of {:g} m unplowed "
                                               "(plan.pass_rounding: nearest)",
                                               what, strips, b_, extent - strips * b_, extent)});
    return gap;
  }

  // ---- blocks of straight passes ----

  /// Passes parallel to y (along_y) or x across `block`, in lands of `per_section`, a turn
  /// between consecutive passes; sections are numbered from `section_base + 1`.
  void discrete_block(const field::Rect& block, bool along_y, int per_section, Part part, int section_base) {
    const double across = along_y ? block.width() : block.height();
    const double lo_across = along_y ? block.x0 : block.y0;
    const double lo = along_y ? block.y0 : block.x0, hi = along_y ? block.y1 : block.x1;
    const int passes = field::strip_count(across, b_, round_up_);
    note_gap(across, passes, hi - lo, part == Part::inner ? "inner block" : "headland strip");
    const auto order = order_with_lands(passes, per_section, in_.plan.inner_pattern);
    auto point = [&](double c, double a) { return along_y ? Vector2d(c, a) : Vector2d(a, c); };
    // Slot j's pass runs at (j + ½)b. A last strip narrower than b is plowed with the plow's edge
    // on the block's edge (the plow overlaps the strip before it), not centred on the strip,
    // which would put the tractor over the bund; a block narrower than b is plowed centred.
    auto centre = [&](int j) {
      const double c = (j + 0.5) * b_;
      return lo_across + ((j + 1) * b_ <= across + 1e-9 ? c : std::max(across - b_ / 2, across / 2));
    };
    for (std::size_t i = 0; i < order.size(); ++i) {
      const int slot = order[i].first;
      const double c = centre(slot);
      // A clipped last strip is plowed with the whole plow against the edge: it works b, b − w of
      // it over the strip before (a block narrower than b is worked only where it lies).
      const double strip = std::min(b_, across - slot * b_);
      const bool against_edge = strip < b_ - 1e-9 && across >= b_ - 1e-9;
      const double width = against_edge ? b_ : strip;
      if (against_edge)
        plan_.plowed_twice.push_back(
            {(b_ - strip) * (hi - lo),
             fmt::format("{}: the last strip, {:.3f} m wide, is worked with the whole {:g} m implement against the edge, "
                         "over {:.3f} m of the strip before it",
                         part == Part::inner ? "inner block" : "headland strip", strip, b_, b_ - strip)});
      const bool forward = i % 2 == 0;
      const Vector2d from = point(c, forward ? lo : hi), to = point(c, forward ? hi : lo);
      add(work(from, to, width, part, section_base + order[i].second + 1, 0));
      if (i + 1 == order.size()) break;
      const int next = order[i + 1].first;
      const double c_next = centre(next);
      // Whole slots: |Δj|·b exactly (the turn-type rule compares intervals with 2r).
      const bool whole = (std::max(slot, next) + 1) * b_ <= across + 1e-9;
      add_turn(to, point(c_next, forward ? hi : lo), plan_.ops.back().heading_rad,
               whole ? std::abs(next - slot) * b_ : std::abs(c_next - c), part,
               section_base + order[i].second + 1, 1.0);
    }
  }

  /// The closed form's block: across/b passes as a real number and as many turns, priced at the
  /// mean turn time over intervals 0…section (the phantom transition included), integrated with
  /// Gauss-Legendre nodes between the policy's breakpoints.
  void fractional_block(const field::Rect& block, bool along_y, double section_m, Part part, int section) {
    const double across = along_y ? block.width() : block.height();
    const double passes = across / b_;
    const Vector2d from = along_y ? Vector2d(block.x0 + b_ / 2, block.y0) : Vector2d(block.x0, block.y0 + b_ / 2);
    const Vector2d to = along_y ? Vector2d(block.x0 + b_ / 2, block.y1) : Vector2d(block.x1, block.y0 + b_ / 2);
    add(work(from, to, b_, part, section, 0, passes));
    std::vector<double> cuts{0.0};
    for (double x : policy_.breakpoints(0.0, section_m, r_, pricer_)) cuts.push_back(x);
    cuts.push_back(section_m);
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
      for (const auto& [x, w] : gauss3(cuts[k], cuts[k + 1]))
        add_turn(to, to, plan_.ops.back().heading_rad, x, part, section, passes * w / section_m);
  }

  // ---- peripheral methods ----

  /// Mixed (混合耕法, Fig. 9): each W × l headland's middle strip as one land of l/b passes with
  /// its turns in the corners, then its two l × l corners reverse-plowed.
  void mixed() {
    const double W = in_.field.width_m, L = in_.field.length_m, l = in_.field.headland_m;
    const int strips = in_.plan.mixed_headland_strips;
    const bool fractional = in_.accounting == Accounting::fractional;
    const std::array<field::Rect, 2> headlands{field::Rect{l, 0, W - l, l}, field::Rect{l, L - l, W - l, L}};
    for (int h = 0; h < 2; ++h) {
      const field::Rect& s = headlands[h];
      if (h < strips) {
        if (fractional)
          fractional_block(s, false, l, Part::headland_strip, h + 1);
        else
          discrete_block(s, false, field::strip_count(l, b_, round_up_), Part::headland_strip, h);
      } else {
        plan_.unplowed.push_back({s.area(), fmt::format("middle strip of headland {} ({:g} m × {:g} m) left unplowed: "
                                                        "plan.mixed_headland_strips = 1 is the paper's accounting (E9)",
                                                        h + 1, s.width(), s.height())});
        plan_.incomplete = "plan.mixed_headland_strips = 1 leaves one headland strip unplowed";
      }
      if (fractional) {
        reverse_run({l, s.y0 + b_ / 2}, 0.0, l, b_, Part::headland_corner, h + 1, 2.0 * l / b_);
        continue;
      }
      const int runs = field::strip_count(l, b_, round_up_);
      note_gap(l, runs, 2 * l, "headland corners");
      for (int corner = 0; corner < 2; ++corner) {
        const double x = corner == 0 ? l : W - l;
        for (int j = 0; j < runs; ++j)
          reverse_run({x, s.y0 + strip_centre(j, l)}, corner == 0 ? 0.0 : kPi, l, std::min(b_, l - j * b_),
                      Part::headland_corner, h + 1, 1.0);
      }
    }
  }

  /// Back plowing (後退耕法, Fig. 11): each headland split at W/2, each half reverse-plowed in l/b runs.
  void back() {
    const double W = in_.field.width_m, L = in_.field.length_m, l = in_.field.headland_m;
    const bool fractional = in_.accounting == Accounting::fractional;
    const int runs = field::strip_count(l, b_, round_up_);
    for (int h = 0; h < 2; ++h) {
      const double y0 = h == 0 ? 0.0 : L - l;
      if (fractional) {
        reverse_run({W / 2, y0 + b_ / 2}, 0.0, W / 2, b_, Part::back_half, h + 1, 2.0 * l / b_);
        continue;
      }
      note_gap(l, runs, W, "back-plowed headland");
      for (int half = 0; half < 2; ++half)
        for (int j = 0; j < runs; ++j)
          reverse_run({W / 2, y0 + strip_centre(j, l)}, half == 0 ? kPi : 0.0, W / 2, std::min(b_, l - j * b_),
                      Part::back_half, h + 1, 1.0);
    }
  }

  /// Semi-continuous (半接續耕法, Fig. 12): l/b laps from the outside in, each of four runs in a
  /// pinwheel (W − l, L − l, W − l, L − l, each from the bund to l short of the next bund), a
  /// corner manoeuvre before every run but the first.
  void semi_continuous() {
    const double W = in_.field.width_m, L = in_.field.length_m, l = in_.field.headland_m;
    const bool physical = in_.plan.corner_distance == CornerDistance::physical;
    if (in_.accounting == Accounting::fractional) {
      const double laps = l / b_, d = l / 2;
      const std::array<std::pair<Vector2d, Vector2d>, 4> runs{{{{0, d}, {W - l, d}},
                                                               {{W - d, 0}, {W - d, L - l}},
                                                               {{W, L - d}, {l, L - d}},
                                                               {{d, L}, {d, l}}}};
      for (const auto& [from, to] : runs) add(work(from, to, b_, Part::ring, 0, 0, laps));
      // 4·l/b corners at x = l (the paper), or at the lap-average physical distance l/2 + r.
      add_corner(runs[3].second, runs[0].first, 3 * kPi / 2, physical ? d + r_ : l, 0, 4 * laps);
      return;
    }
    const int laps = field::strip_count(l, b_, round_up_);
    note_gap(l, laps, 2 * (W + L - 2 * l), "semi-continuous ring");
    bool first = true;
    for (int k = 1; k <= laps; ++k) {
      const double d = strip_centre(k - 1, l), width = std::min(b_, l - (k - 1) * b_);
      const std::array<std::pair<Vector2d, Vector2d>, 4> runs{{{{0, d}, {W - l, d}},
                                                               {{W - d, 0}, {W - d, L - l}},
                                                               {{W, L - d}, {l, L - d}},
                                                               {{d, L}, {d, l}}}};
      for (const auto& [from, to] : runs) {
        if (!first) add_corner(pos_.p, from, pos_.heading_rad, physical ? d + r_ : l, k, 1.0);
        first = false;
        add(work(from, to, width, Part::ring, 0, k));
      }
    }
  }

  void add_corner(Vector2d from, Vector2d to, double heading, double reverse_m, int lap, double weight) {
    Operation c = make(OpKind::corner, Part::ring_corner, from, to, heading, weight, 0, lap);
    c.interval_m = reverse_m;
    // Lift, drive on (or back) to where a left quarter arc of r lands on the next side's line,
    // the arc, then reverse to the bund where the next side starts; lower.
    const Vector2d u(std::cos(heading), std::sin(heading)), v(-std::sin(heading), std::cos(heading));
    const double ahead = (to - from).dot(u) - r_, back = r_ - (to - from).dot(v);
    if (paths_)
      c.path = path::Path({from, heading})
                   .straight(std::abs(ahead), ahead >= 0 ? path::Drive::forward : path::Drive::reverse)
                   .arc(r_, kPi / 2)
                   .straight(std::abs(back), back >= 0 ? path::Drive::reverse : path::Drive::forward);
    add(std::move(c), heading + kPi / 2);
  }

  /// Continuous (連續耕法, Fig. 14): l/b laps without stopping, each corner a plowing arc of
  /// radius r1; the unplowed corner pieces are reverse-plowed last in ⌈r1√2/b⌉ diagonal runs of l√2.
  void continuous() {
    const double W = in_.field.width_m, L = in_.field.length_m, l = in_.field.headland_m;
    const double r1 = in_.plan.arc_radius_m;
    const bool fractional = in_.accounting == Accounting::fractional;
    const int laps = field::strip_count(l, b_, round_up_);
    const double d_max = fractional ? l / 2 : strip_centre(laps - 1, l);
    if (std::min(W, L) - 2 * d_max - 2 * r1 < -1e-9)
      throw PlanError("plan.arc_radius_m",
                      fmt::format("continuous laps need 2·r1 + 2·(l − b/2) ≤ min(W, L) = {:g} m; r1 = {:g} m is too large",
                                  std::min(W, L), r1));
    double ring_worked = 0.0;
    const std::size_t first_op = plan_.ops.size();
    auto lap_ops = [&](double d, double width, int k, double weight) {
      const std::array<Vector2d, 8> p{Vector2d{d + r1, d},     Vector2d{W - d - r1, d}, Vector2d{W - d, d + r1},
                                      Vector2d{W - d, L - d - r1}, Vector2d{W - d - r1, L - d},
                                      Vector2d{d + r1, L - d}, Vector2d{d, L - d - r1}, Vector2d{d, d + r1}};
      for (int side = 0; side < 4; ++side) {
        add(work(p[2 * side], p[2 * side + 1], width, Part::ring, 0, k, weight));
        Operation a = make(OpKind::arc, Part::ring, p[2 * side + 1], p[(2 * side + 2) % 8], side * kPi / 2, weight, 0, k);
        a.length_m = kPi * r1 / 2;
        a.worked_width_m = width;
        if (paths_) a.path = path::Path({a.start, a.heading_rad}).arc(r1, kPi / 2, path::Drive::forward, true);
        add(std::move(a), a.heading_rad + kPi / 2);
      }
    };
    double ring_gap = 0.0;
    if (fractional) {
      lap_ops(l / 2, b_, 0, l / b_);
    } else {
      ring_gap = note_gap(l, laps, 2 * (W + L - 2 * l), "continuous ring");
      for (int k = 1; k <= laps; ++k) lap_ops(strip_centre(k - 1, l), std::min(b_, l - (k - 1) * b_), k, 1.0);
    }
    const double runs = fractional ? r1 * std::numbers::sqrt2 / b_ : std::ceil(r1 * std::numbers::sqrt2 / b_ - 1e-9);
    const std::array<std::pair<Vector2d, double>, 4> corners{
        {{{l, l}, -3 * kPi / 4}, {{W - l, l}, -kPi / 4}, {{W - l, L - l}, kPi / 4}, {{l, L - l}, 3 * kPi / 4}}};
    for (int c = 0; c < 4; ++c) {
      if (fractional) {
        reverse_run(corners[c].first, corners[c].second + kPi, l * std::numbers::sqrt2, b_, Part::ring_corner, c + 1, runs);
        continue;
      }
      // The runs lie side by side across the corner's diagonal, b apart, centred on it.
      const double h = corners[c].second + kPi;
      const Vector2d across(-std::sin(h), std::cos(h));
      for (int j = 0; j < static_cast<int>(runs); ++j)
        reverse_run(corners[c].first + (j - (runs - 1) / 2.0) * b_ * across, h, l * std::numbers::sqrt2, b_,
                    Part::ring_corner, c + 1, 1.0);
    }
    for (std::size_t i = first_op; i < plan_.ops.size(); ++i) ring_worked += plan_.ops[i].worked_area_m2();
    const double ring_area = 2 * l * (W + L - 2 * l) - ring_gap;  // what the laps should cover
    const double excess = ring_worked - ring_area;
    if (excess > 1e-6)
      plan_.plowed_twice.push_back(
          {excess, fmt::format("continuous ring: the arcs plow into the corner squares that the {:g} reverse runs "
                               "of {:.2f} m per corner plow again",
                               runs, l * std::numbers::sqrt2)});
    else if (excess < -1e-6)
      plan_.unplowed.push_back({-excess, "continuous ring: corner pieces the arcs and reverse runs do not reach"});
  }

  const PlanInput& in_;
  turn::TurnPricer pricer_;
  double b_, r_;
  bool round_up_;
  int n_;
  bool paths_;
  turn::TurnPolicy policy_;
  Plan plan_;
  path::Pose pos_;
  bool has_pos_ = false;
};

}  // namespace

namespace {
/// The scenario key whose value sets an operation's time under the paper model.
std::string duration_key(const Operation& op) {
  switch (op.kind) {
    case OpKind::work: return "implement.speed_m_s";
    case OpKind::turn: return "time_model.turn_" + std::string(turn::name(*op.turn_type));
    case OpKind::reverse: return "time_model.reverse_run";
    case OpKind::corner: return "time_model.corner";
    case OpKind::arc: return "time_model.arc_speed_m_s";
    case OpKind::transfer: return "time_model.transfer_speed_m_s";
  }
  return "time_model";
}
}  // namespace

double estimated_operations(const PlanInput& in) {
  const double b = in.implement.width_m;
  // Inner passes and their turns across the field; each headland strip of every method is worked by
  // at most 4 passes, 4 corners or turns and their reverse runs and transfers in a lap.
  return 2 * std::ceil(in.field.width_m / b) + 16 * std::ceil(in.field.headland_m / b) + 16;
}

int passes_per_section(const PlanInput& in) {
  return std::max(1, static_cast<int>(std::lround(in.plan.section_m / in.implement.width_m)));
}

std::vector<int> pass_order(int passes, int per_section, InnerPattern pattern) {
  std::vector<int> out;
  for (const auto& [slot, land] : order_with_lands(passes, per_section, pattern)) out.push_back(slot);
  return out;
}

Plan build_plan(const PlanInput& in, Peripheral method, const timing::TimeModel& model) {
  return Builder(in, method, model).build();
}

std::vector<core::KeyProblem> check_geometry(const PlanInput& in) {
  std::vector<core::KeyProblem> out;
  const double b = in.implement.width_m, l = in.field.headland_m;
  if (l < b)
    out.push_back({"field.headland_m", fmt::format("must be ≥ implement.width_m = {:g} m (got {:g})", b, l)});
  for (const auto& [key, side] : {std::pair{"field.width_m", in.field.width_m}, std::pair{"field.length_m", in.field.length_m}})
    if (side - 2 * l < b - 1e-9)
      out.push_back({key, fmt::format("must be ≥ 2·field.headland_m + implement.width_m = {:g} m (got {:g})", 2 * l + b, side)});
  if (in.plan.section_m < b - 1e-9)
    out.push_back({"plan.section_m", fmt::format("must be ≥ implement.width_m = {:g} m (got {:g})", b, in.plan.section_m)});
  if (in.plan.mixed_headland_strips != 1 && in.plan.mixed_headland_strips != 2)
    out.push_back({"plan.mixed_headland_strips", fmt::format("must be 1 or 2 (got {})", in.plan.mixed_headland_strips)});
  // A bound on the plan's size (memory, time), before any plan is built.
  if (const double n = estimated_operations(in); n > static_cast<double>(kMaxOperations))
    out.push_back({"implement.width_m",
                   fmt::format("gives about {:.3g} operations per plan ({:g} m passes across a {:g} m × {:g} m field with {:g} m "
                               "headlands); a plan holds at most {}: use a wider implement or a smaller field",
                               n, b, in.field.width_m, in.field.length_m, l, kMaxOperations)});
  if (in.tractor.rear_overhang_m >= in.tractor.length_m)
    out.push_back({"tractor.rear_overhang_m", fmt::format("must be less than tractor.length_m ({:g} m), got {:g} m",
                                                          in.tractor.length_m, in.tractor.rear_overhang_m)});
  return out;
}

std::vector<core::KeyProblem> check(const PlanInput& in, const timing::TimeModel& model) {
  std::vector<core::KeyProblem> out = check_geometry(in);
  if (!out.empty()) return out;
  // The rest is whatever stops a plan from being built or timed: try it.
  const std::vector<Peripheral> methods =
      in.plan.peripheral == Peripheral::best
          ? std::vector<Peripheral>{Peripheral::mixed, Peripheral::back, Peripheral::semi_continuous, Peripheral::continuous}
          : std::vector<Peripheral>{in.plan.peripheral};
  std::vector<core::KeyProblem> failures, bad_times;
  for (Peripheral m : methods) {
    Plan p;
    try {
      p = build_plan(in, m, model);
    } catch (const PlanError& e) {
      failures.push_back({e.key(), methods.size() > 1 ? fmt::format("{}: {}", name(m), e.what()) : e.what()});
      continue;
    }
    // Every operation must take a finite, non-negative time under the model (a fitted line can go
    // negative at large intervals). Unlike an infeasible method, `best` cannot skip this.
    for (const Operation& op : p.ops) {
      const double d = model.duration_s(op);
      if (std::isfinite(d) && d >= 0.0) continue;
      const std::string what = op.kind == OpKind::turn || op.kind == OpKind::corner
                                   ? fmt::format("{} at x = {:g} m", name(op.kind), op.interval_m)
                                   : fmt::format("{} of {:g} m", name(op.kind), op.length_m);
      const core::KeyProblem problem{duration_key(op),
                                     fmt::format("gives {:.4g} s for a {}; every time must be finite and ≥ 0", d, what)};
      if (std::none_of(bad_times.begin(), bad_times.end(), [&](const auto& b2) { return b2.key_path == problem.key_path; }))
        bad_times.push_back(problem);
    }
  }
  if (!bad_times.empty()) return bad_times;
  if (failures.size() == methods.size()) {  // `best` needs one method that works
    std::sort(failures.begin(), failures.end(), [](const auto& a, const auto& b2) { return a.key_path < b2.key_path; });
    failures.erase(std::unique(failures.begin(), failures.end(),
                               [](const auto& a, const auto& b2) { return a.message == b2.message; }),
                   failures.end());
    return failures;
  }
  return {};
}

}  // namespace tillsim::plan
