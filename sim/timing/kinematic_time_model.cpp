// The kinematic time model: every operation's time from its own path (lengths by driving mode,
// cusps, lifting and lowering) and the tractor's speeds. Unlike the paper's model it prices every
// turn type, measured or not.
#include <stdexcept>

#include <fmt/format.h>

#include "tillsim/timing/time_model.hpp"
#include "tillsim/turn/turn_path.hpp"

namespace tillsim::timing {

namespace {

class KinematicTimeModel final : public TimeModel {
 public:
  KinematicTimeModel(const vehicle::TractorDef& t, const vehicle::ImplementDef& i) : t_(t), work_speed_m_s_(i.speed_m_s) {}

  std::string_view name() const override { return "kinematic"; }

  bool needs_paths() const override { return true; }
  bool reads_transfer_length() const override { return true; }
  bool reads_paper_measures() const override { return false; }
  std::optional<double> turn_s(turn::TurnType type, double x) const override {
    const auto p = turn::local_turn_path(type, t_.min_turn_radius_m, x);
    if (!p) return std::nullopt;
    return path_s(*p) + t_.lift_lower_s;
  }

  double duration_s(const route::Operation& op) const override {
    const double s = path_s(op.path);
    switch (op.kind) {
      case route::OpKind::work:
      case route::OpKind::arc: return s;
      case route::OpKind::transfer: return s;  // driven lifted between two manoeuvres: its path only
      case route::OpKind::turn:
      case route::OpKind::reverse:
      case route::OpKind::corner: return s + t_.lift_lower_s;
    }
    return s;
  }

 private:
  /// Driving time along a path: each length at its speed, plus the cusps. Operations meet driving
  /// forward, so a path that starts or ends in reverse has a change of direction there too.
  double path_s(const path::Path& p) const {
    const auto b = path::breakdown(p);
    const auto& segs = p.segments();
    const int boundary = segs.empty() ? 0
                                      : (segs.front().drive == path::Drive::reverse) + (segs.back().drive == path::Drive::reverse);
    return b.working_straight_m / work_speed_m_s_ + b.working_arc_m / t_.working_arc_speed_m_s +
           b.forward_straight_m / t_.travel_speed_m_s + b.forward_arc_m / t_.turn_speed_m_s +
           b.reverse_straight_m / t_.reverse_speed_m_s + b.reverse_arc_m / t_.reverse_turn_speed_m_s +
           (b.cusps + boundary) * t_.cusp_s;
  }

  vehicle::TractorDef t_;
  double work_speed_m_s_;
};

}  // namespace

namespace detail {
std::unique_ptr<TimeModel> make_kinematic(const TimeModelDef&, const vehicle::TractorDef& tractor,
                                          const vehicle::ImplementDef& implement) {
  return std::make_unique<KinematicTimeModel>(tractor, implement);
}
}  // namespace detail

}  // namespace tillsim::timing
