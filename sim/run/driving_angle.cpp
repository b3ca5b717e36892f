// The search of `plan.driving_angle_deg: best`: a scan of whole degrees, then golden sections.
#include "tillsim/run/driving_angle.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "tillsim/core/parallel.hpp"
#include "tillsim/run/run.hpp"
#include "tillsim/scenario/load.hpp"

namespace tillsim::run {

namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

/// Drives the scenario at `angle_deg` (its frame derived again); false when it then fails its checks.
bool drive_at(scenario::Scenario& s, double angle_deg) {
  if (!scenario::set_key(s, "plan.driving_angle_deg", fmt::format("{:.17g}", angle_deg)).empty()) return false;
  return scenario::derive(s).empty() && scenario::check(s).empty();
}

/// The total of the chosen method at `angle_deg`, without the clearance check; kNone when the
/// field cannot be planned so.
double score(const scenario::Scenario& s, double angle_deg) {
  scenario::Scenario c = s;
  c.clearance.mode = check::ClearanceMode::off;
  if (!drive_at(c, angle_deg)) return kNone;
  try {
    return simulate(c, {.summary_only = true, .totals_only = true}).result().total_s;
  } catch (const Unworkable&) {
    return kNone;
  }
}

/// Scores of 0°, 1°, …, 179°, each in its own slot (the answer is the same on any number of threads).
std::vector<double> scan(const scenario::Scenario& s, unsigned jobs) {
  std::vector<double> out(180, kNone);
  core::for_each_index(out.size(), jobs, [&](std::size_t a) { out[a] = score(s, static_cast<double>(a)); });
  return out;
}

}  // namespace

void settle_driving_angle(scenario::Scenario& s, unsigned jobs) {
  if (!s.plan.driving_angle_best) return;
  const std::vector<double> scores = scan(s, jobs);
  int tried = static_cast<int>(scores.size());
  double best_deg = 0, best_s = kNone;
  for (std::size_t a = 0; a < scores.size(); ++a)
    if (scores[a] < best_s) best_s = scores[a], best_deg = static_cast<double>(a);
  if (best_s == kNone) {
    // Every angle failed: the default direction's own reason is the one to give.
    scenario::Scenario at_default = s;
    at_default.plan.driving_angle_best = false;
    (void)simulate(at_default, {.summary_only = true, .replicate = false});
    throw Unworkable("no driving direction from 0° to 179° can work the field", {});
  }
  // Golden sections within 1° of the best whole degree, on the 0.01° grid: totals move in steps
  // (pass counts are whole), so the refined angle is kept only when it is faster.
  const double golden = (std::sqrt(5.0) - 1) / 2;
  const auto on_grid = [](double a) { return std::round(a * 100) / 100; };
  double lo = best_deg - 1, hi = best_deg + 1;
  double x1 = on_grid(hi - golden * (hi - lo)), x2 = on_grid(lo + golden * (hi - lo));
  double f1 = score(s, x1), f2 = score(s, x2);
  tried += 2;
  while (hi - lo > 0.02 && x1 < x2) {
    if (f1 <= f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = on_grid(hi - golden * (hi - lo));
      if (x1 >= x2) break;
      f1 = score(s, x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = on_grid(lo + golden * (hi - lo));
      if (x2 <= x1) break;
      f2 = score(s, x2);
    }
    ++tried;
  }
  if (f1 < best_s) best_s = f1, best_deg = x1;
  if (f2 < best_s) best_s = f2, best_deg = x2;
  const double chosen = std::fmod(best_deg + 180, 180.0);
  if (!drive_at(s, chosen == 0.0 ? 0.0 : chosen)) throw std::logic_error("the fastest driving angle no longer derives");
  s.field.frame.angles_tried = tried;
}

}  // namespace tillsim::run
