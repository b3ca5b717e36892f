#pragma once
/// Paths of the 180° headland turns (docs/formulas.md §2.4) and their measures. Local frame: the
/// pass ends at (0, 0) heading 0 (+x runs into the headland), the next pass starts at (0, x)
/// heading π, x metres to the left. turn_path() places that in the field frame.

#include <array>
#include <optional>
#include <span>
#include <string>

#include "tillsim/path/path.hpp"
#include "tillsim/turn/turn_type.hpp"

namespace tillsim::turn {

/// The turn in its local frame, or empty (with the reason in *why) outside the type's domain.
[[nodiscard]] std::optional<path::Path> local_turn_path(TurnType type, double radius_m, double interval_m,
                                                        std::string* why = nullptr);

/// The turn in the field frame from `exit` (end of the finished pass) to `entry` (start of the next
/// pass, heading opposite to exit's). The interval and the side (left or right) come from the poses;
/// where the next pass lies on the same line, from `on_line` (+1 left, −1 right).
[[nodiscard]] std::optional<path::Path> turn_path(TurnType type, double radius_m, const path::Pose& exit,
                                                  const path::Pose& entry, std::string* why = nullptr, double on_line = 1.0);

/// The turn between two pass ends that do not lie level (passes ending on a headland line at an
/// angle to them, docs/formulas.md §2.6): `type` at the interval across, from `exit` to `entry`
/// (headings opposite), the offset k along the passes a straight driven forward, lifted: after the
/// turn where the next pass starts short of where this one ended (on to it), before it where it
/// starts beyond (on to level with it, as a driver runs on to the end of a longer line). Its length
/// is the type's at the interval plus |k|. `on_line` as for turn_path. Empty outside the domain.
[[nodiscard]] std::optional<path::Path> offset_turn_path(TurnType type, double radius_m, const path::Pose& exit,
                                                         const path::Pose& entry, double on_line = 1.0);

/// The 90° corner turns for ring work (docs/formulas.md §2.5).
enum class CornerTurn {
  round,    ///< a quarter arc inside the corner, πr/2 (leaves an unworked patch)
  reverse,  ///< three-point: overshoot r, reverse quarter arc, run in r: 2r + πr/2
  loop,     ///< overshoot r, 270° loop the other way, run in r: 3πr/2 + 2r, forward only
};
inline constexpr std::array<CornerTurn, 3> kCornerTurns{CornerTurn::round, CornerTurn::reverse, CornerTurn::loop};
/// "corner_round", "corner_reverse", "corner_loop".
[[nodiscard]] std::string_view name(CornerTurn c);
[[nodiscard]] std::optional<CornerTurn> corner_turn_from_name(std::string_view s);

/// A corner turn in its local frame: the side ends going +x; the next side starts at the
/// corner point (0, 0) heading +y (the round corner starts r before it, at (−r, 0)).
[[nodiscard]] path::Path corner_turn_path(CornerTurn c, double radius_m);

/// What `tillsim turn` reports of one turn (local frame, metres).
struct TurnMeasures {
  double length_m = 0.0;
  double forward_m = 0.0;
  double reverse_m = 0.0;
  int cusps = 0;
  double depth_m = 0.0;  ///< furthest reach beyond the pass-end line (the headland it needs)
  double bulge_m = 0.0;  ///< furthest reach sideways beyond the outer of the two passes (Ω's r − x/2)
};
[[nodiscard]] TurnMeasures measure(const path::Path& local, double interval_m);

/// Exact extent of a path (m): the smallest box holding every pose, arcs included.
struct Extent {
  double min_x, max_x, min_y, max_y;
};
[[nodiscard]] Extent extent(const path::Path& p);
/// Exact extent of points fixed to the vehicle (its frame: x ahead of the reference point, y to its
/// left) carried along the path. A convex part stays inside a convex field when its vertices do,
/// so for a rectangular field this box decides whether the machine leaves it.
[[nodiscard]] Extent extent(const path::Path& p, std::span<const Eigen::Vector2d> body);
/// How far points fixed to the vehicle reach along a unit direction n over the path: the largest
/// n·q of any of them at any pose, and the first pose (and distance along the path) where it is
/// reached. Exact: the largest is at a segment's end, or inside an arc where a point's bearing
/// from the arc's centre is n's.
struct Furthest {
  double along_m;
  path::Pose pose;
  double s_m;
};
/// One result per direction (`out` as long as `directions`).
void furthest(const path::Path& p, std::span<const Eigen::Vector2d> body, std::span<const Eigen::Vector2d> directions,
              std::span<Furthest> out);

}  // namespace tillsim::turn
