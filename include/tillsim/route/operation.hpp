#pragma once
/// The route: the operations that work a field, in order, for the time models to price and the
/// engine to run. An operation keeps apart what the paper counts of it (PaperMeasure: what the
/// paper's time model reads), what it works (its worked width), and how it is driven (its path).

#include <optional>
#include <string>

#include <Eigen/Core>

#include "tillsim/path/path.hpp"
#include "tillsim/turn/turn_type.hpp"

namespace tillsim::route {

/// What an operation does; the summary breaks time down by these.
enum class OpKind {
  work,      ///< a working pass or run at the working speed
  turn,      ///< a 180° headland turn between two passes
  reverse,   ///< a reverse-plowing run: reverse x with the plow lifted, then plow x
  corner,    ///< a semi-continuous corner: lift, turn 90°, reverse to the bund, lower
  arc,       ///< a plowing arc of the continuous method
  transfer,  ///< moving between two operations without working
};
inline constexpr int kOpKinds = 6;
/// "work", "turn", "reverse", "corner", "arc", "transfer".
[[nodiscard]] const char* name(OpKind k);

/// Which part of the field an operation belongs to.
enum class Part { inner, headland_strip, headland_corner, back_half, ring, ring_corner };
/// "inner", "headland_strip", ...
[[nodiscard]] const char* name(Part p);

/// The quantities the paper counts of an operation, which its time model reads (Appendices 1-4).
struct PaperMeasure {
  double length_m = 0.0;           ///< work, arc, reverse run: the worked length; transfer: the distance
  double turn_interval_m = 0.0;    ///< turn: the distance between the two passes, x
  double corner_reverse_m = 0.0;   ///< corner: the reverse distance x of the manoeuvre
  /// The one number the paper's regression of this kind reads: the turn interval of a turn, the
  /// reverse distance of a corner, the length of anything else.
  [[nodiscard]] double interval_or_length(OpKind k) const {
    return k == OpKind::turn ? turn_interval_m : k == OpKind::corner ? corner_reverse_m : length_m;
  }
};

/// One operation in the field frame (origin at the lower-left corner, x across, y along).
struct Operation {
  OpKind kind = OpKind::work;
  Part part = Part::inner;
  int agent = 0;                ///< the machine that does it (0: the first or only one)
  int section = 0;              ///< land (inner block) or headland (1, 2), 0 when none
  int lap = 0;                  ///< ring lap, from the outside (1…), 0 when none
  Eigen::Vector2d start{0, 0};
  Eigen::Vector2d end{0, 0};
  double heading_rad = 0.0;     ///< driving heading at the start (0 = +x, π/2 = +y)
  std::optional<turn::TurnType> turn_type;  ///< turns only: the type the paper's accounting prices
  /// A turn driven as another type: to keep the machine inside a bund beside the passes, or where
  /// the interval as driven is outside the paper's type's domain.
  std::optional<turn::TurnType> driven_type;
  PaperMeasure paper;
  double worked_width_m = 0.0;  ///< width plowed (the last strip may be clipped); 0 when not working
  /// Of the paper's length, what the implement does not reach as the machine is driven (it stops
  /// short of a bund, or keeps the margin behind); worked area leaves it out.
  double unworked_m = 0.0;
  /// How many such operations this one stands for: 1, except in fractional accounting, where one
  /// operation is priced for a real number of them (the closed form's counts).
  double weight = 1.0;
  /// The manoeuvre as driven: segments with their direction (cusps) and whether the implement
  /// works. Consecutive operations of a discrete plan join in position and heading. Empty but for
  /// transfers when the plan was built without paths.
  path::Path path;
  /// Worked area of this operation, weight included, m².
  [[nodiscard]] double worked_area_m2() const { return weight * worked_width_m * (paper.length_m - unworked_m); }
};

/// "work", "turn omega", "turn omega driven as hook_away", …: the kind, and a turn's types.
[[nodiscard]] std::string label(const Operation& op);

}  // namespace tillsim::route
