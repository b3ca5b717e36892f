#pragma once
/// The noise of a stochastic run: the scatter of the measured manoeuvre times about the lines the
/// time model prices them by, drawn from reproducible streams. Working passes and transfers carry
/// none; every other manoeuvre's time is the model's plus a draw, never below what its path allows.

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "tillsim/route/operation.hpp"
#include "tillsim/timing/time_model.hpp"
#include "tillsim/vehicle/vehicle.hpp"

namespace tillsim::timing {

/// What a draw is for: a measured series each, and the turns of types never measured, which share
/// the residuals of all measured turns.
enum class NoiseClass { u, omega, figure8, v, other_turn, reverse_run, corner, arc_speed };
inline constexpr int kNoiseClasses = 8;
/// "u", "omega", "figure8", "v", "other_turn", "reverse_run", "corner", "arc_speed".
[[nodiscard]] const char* name(NoiseClass c);

/// A reproducible stream: std::mt19937_64 (whose output the standard fixes) seeded by SplitMix64
/// from (seed, replication, agent, class), turned into uniforms and normals by the code here (the
/// standard library's distributions differ from one implementation to another).
class Stream {
 public:
  Stream(std::uint64_t seed, std::uint64_t replication, std::uint64_t agent, std::uint64_t noise_class);
  /// In [0, 1), from the top 53 bits of one output.
  double uniform();
  /// A standard normal by Box–Muller from two uniforms (the pair's second value is not kept, so
  /// every draw takes two outputs).
  double normal();

 private:
  std::mt19937_64 engine_;
};

/// The residuals of the calibration data about the time model's lines, per class, centred.
class Noise {
 public:
  /// Residuals of `def.stochastic.measurements` (the paper's appendices when empty): a turn's
  /// about model.turn_s (its own line of that type), a reverse run's and a corner's about def's
  /// lines, an arc speed's about V3; each class then centred to mean zero. A turn type the data do
  /// not measure draws from the pool of every centred turn residual.
  Noise(const TimeModelDef& def, const TimeModel& model, const vehicle::TractorDef& tractor, const vehicle::ImplementDef& implement);

  /// The class an operation draws from; none for passes, transfers, and classes without data.
  [[nodiscard]] std::optional<NoiseClass> class_of(const route::Operation& op) const;
  [[nodiscard]] const std::vector<double>& residuals(NoiseClass c) const { return residuals_[static_cast<int>(c)]; }
  /// The residuals' sample standard deviation (n − 1), s (m/s for arc speeds).
  [[nodiscard]] double sd(NoiseClass c) const { return sd_[static_cast<int>(c)]; }
  /// One draw of the class's noise from `stream`.
  [[nodiscard]] double draw(NoiseClass c, Stream& stream) const;
  /// The operation's time with noise e (s; for an arc, m/s added to its speed), weight applied,
  /// never below its physical minimum.
  [[nodiscard]] double apply(const route::Operation& op, double model_s, double e) const;
  /// The fastest the operation can be driven: its path at the machine's top speed, without time
  /// for cusps or for the implement, weight applied.
  [[nodiscard]] double minimum_s(const route::Operation& op) const;
  [[nodiscard]] NoiseDistribution distribution() const { return distribution_; }

 private:
  std::array<std::vector<double>, kNoiseClasses> residuals_;
  std::array<double, kNoiseClasses> sd_{};
  NoiseDistribution distribution_;
  double top_speed_m_s_ = 0.0;
};

}  // namespace tillsim::timing
