#pragma once
/// Time models: the duration of every operation of a plan. The engine asks a TimeModel and
/// knows no times of its own, so a kinematic model (durations from path geometry and speeds)
/// plugs in beside the paper's measured regressions.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tillsim/analytic/coefficients.hpp"
#include "tillsim/timing/calibrate.hpp"
#include "tillsim/core/linear_fit.hpp"
#include "tillsim/route/operation.hpp"
#include "tillsim/turn/turn_type.hpp"
#include "tillsim/vehicle/vehicle.hpp"

namespace tillsim::timing {

/// Scenario section `time_model`. The regressions and V3 default to the paper's measured times
/// (analytic::MeasuredTimes, Appendices 1-4): turn_u, turn_omega, turn_figure8, turn_v (180° turns
/// at interval x), reverse_run (one reverse-plowing run of length x), corner (a semi-continuous
/// corner at reverse distance x), arc_speed_m_s (plowing on the continuous method's arcs).
/// How the noise of a stochastic run is drawn (timing/noise.hpp).
enum class NoiseDistribution {
  residuals,  ///< resample the measured residuals, centred
  normal,     ///< a normal law with the residuals' standard deviation
};
/// "residuals", "normal".
[[nodiscard]] const char* name(NoiseDistribution d);

/// The most replications a stochastic run may ask for.
inline constexpr int kMaxReplications = 100000;

/// Section `time_model.stochastic`: replications of the run whose manoeuvre times carry the
/// scatter of the measurements the time model was fitted to. Off while replications is 0.
struct StochasticDef {
  int replications = 0;
  int seed = 1;
  NoiseDistribution distribution = NoiseDistribution::residuals;
  std::string data;  ///< a measurements file (tillsim calibrate --data), relative to the scenario; empty: the paper's
  std::vector<Measurement> measurements;  ///< read from `data` as the scenario is loaded; empty: the paper's
  [[nodiscard]] bool on() const { return replications > 0; }
};

struct TimeModelDef : analytic::MeasuredTimes {
  std::string kind = "paper";
  double transfer_speed_m_s = 0.0;  ///< 0: transfers take no time, as in the paper
  StochasticDef stochastic;
};

/// Maps operations to durations. Implementations are stateless after construction and thread-safe.
class TimeModel {
 public:
  virtual ~TimeModel() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// Duration of one operation (its weight not applied), s.
  [[nodiscard]] virtual double duration_s(const route::Operation& op) const = 0;
  /// Time of one 180° turn of this type at interval x, s, or empty when the model has no time for
  /// this type (the paper measured only u, omega, figure8 and v). The policies compare these.
  [[nodiscard]] virtual std::optional<double> turn_s(turn::TurnType type, double interval_m) const = 0;
  /// Whether duration_s reads the operation's path (plans for it must be built with paths).
  [[nodiscard]] virtual bool needs_paths() const = 0;
  /// Whether a transfer's time depends on its length (plans for it must find transfer paths).
  [[nodiscard]] virtual bool reads_transfer_length() const = 0;
  /// Whether duration_s reads an operation's paper measures (route::PaperMeasure: the distances
  /// the paper's regressions take), so that the plan's choice of those distances matters.
  [[nodiscard]] virtual bool reads_paper_measures() const { return true; }
};

/// Makes a time model for one scenario's machine.
using TimeModelFactory = std::function<std::unique_ptr<TimeModel>(const TimeModelDef& def, const vehicle::TractorDef& tractor,
                                                                  const vehicle::ImplementDef& implement)>;

/// Registers a time model under `kind` (lower-case letters, digits and '_'): `time_model.kind`
/// then accepts it everywhere (files, --set, sweep axes). The built-ins, `paper` (the paper's
/// measured regressions) and `kinematic` (times from each operation's path and the tractor's
/// speeds), are registered in sim/timing/registry.cpp. Throws std::invalid_argument for a bad or
/// taken name; call it before the scenarios that use it are loaded.
void register_time_model(const std::string& kind, TimeModelFactory make);

/// The model the definition names. Throws std::invalid_argument for a kind not registered.
[[nodiscard]] std::unique_ptr<TimeModel> make_time_model(const TimeModelDef& def, const vehicle::TractorDef& tractor,
                                                         const vehicle::ImplementDef& implement);

/// The registered kinds, in registration order.
[[nodiscard]] std::vector<std::string> time_model_kinds();

}  // namespace tillsim::timing
