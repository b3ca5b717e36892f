// The paper's time model: its measured regressions, read from each operation's paper quantities
// (never its path). A simulator that drove the turn paths at some speed would not reproduce them.
#include <stdexcept>

#include <fmt/format.h>

#include "tillsim/timing/time_model.hpp"

namespace tillsim::timing {
namespace {

class PaperTimeModel final : public TimeModel {
 public:
  PaperTimeModel(const TimeModelDef& def, double work_speed_m_s) : def_(def), work_speed_m_s_(work_speed_m_s) {}

  std::string_view name() const override { return "paper"; }

  bool needs_paths() const override { return false; }
  bool reads_transfer_length() const override { return def_.transfer_speed_m_s > 0.0; }
  std::optional<double> turn_s(turn::TurnType type, double x) const override {
    switch (type) {
      case turn::TurnType::u: return def_.turn_u(x);
      case turn::TurnType::omega: return def_.turn_omega(x);
      case turn::TurnType::figure8: return def_.turn_figure8(x);
      case turn::TurnType::v: return def_.turn_v(x);
      case turn::TurnType::fishtail:
      case turn::TurnType::rs_ccc:
      case turn::TurnType::hook_away:
      case turn::TurnType::hook_toward: return std::nullopt;  // never measured by the paper
    }
    return std::nullopt;
  }

  double duration_s(const route::Operation& op) const override {
    const route::PaperMeasure& q = op.paper;
    switch (op.kind) {
      case route::OpKind::work: return q.length_m / work_speed_m_s_;
      case route::OpKind::turn:
        if (!op.turn_type) throw std::logic_error("turn operation without a turn type");
        if (const auto t = turn_s(*op.turn_type, q.turn_interval_m)) return *t;
        throw std::logic_error("the paper time model has no time for this turn type");
      case route::OpKind::reverse: return def_.reverse_run(q.length_m);
      case route::OpKind::corner: return def_.corner(q.corner_reverse_m);
      case route::OpKind::arc: return q.length_m / def_.arc_speed_m_s;
      case route::OpKind::transfer: return def_.transfer_speed_m_s > 0.0 ? q.length_m / def_.transfer_speed_m_s : 0.0;
    }
    return 0.0;
  }

 private:
  TimeModelDef def_;
  double work_speed_m_s_;
};

}  // namespace

namespace detail {
std::unique_ptr<TimeModel> make_paper(const TimeModelDef& def, const vehicle::TractorDef&, const vehicle::ImplementDef& implement) {
  return std::make_unique<PaperTimeModel>(def, implement.speed_m_s);
}
}  // namespace detail

}  // namespace tillsim::timing
