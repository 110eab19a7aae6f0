#pragma once
// Parameters of the sheep and shepherd behaviours, as they appear in scenario files
// (`sheep.model.*`, `shepherds.behavior.*`). Defaults documented per field.
//
// Owned by the behaviours library; the scenario loader reads them through describe().

#include <span>

#include "behaviors/describe.hpp"

namespace behaviors {

/// Which controller a sheep runs.
enum class SheepBehavior { Wander, Strombom };
inline constexpr Choice<SheepBehavior> kSheepBehaviorChoices[] = {
    {"wander", SheepBehavior::Wander}, {"strombom", SheepBehavior::Strombom}};
inline std::span<const Choice<SheepBehavior>> choices(SheepBehavior) { return kSheepBehaviorChoices; }

/// Which controller a shepherd runs.
enum class ShepherdBehavior { Goto, Herd, Strombom };
inline constexpr Choice<ShepherdBehavior> kShepherdBehaviorChoices[] = {
    {"goto", ShepherdBehavior::Goto}, {"herd", ShepherdBehavior::Herd},
    {"strombom", ShepherdBehavior::Strombom}};
inline std::span<const Choice<ShepherdBehavior>> choices(ShepherdBehavior) { return kShepherdBehaviorChoices; }

/// Strömbom et al. 2014 sheep model, lengths in the model's own units (multiplied by
/// `scale` to get metres), speeds in model units per control tick.
struct SheepModelParams {
  double scale = 0.1;      ///< m per model unit
  int n_nearest = 10;      ///< neighbours in the local centre of mass
  double ra = 2.0;         ///< model units, sheep-sheep repulsion radius
  double rs = 65.0;        ///< model units, shepherd detection radius
  double h = 0.5;          ///< inertia weight
  double c = 1.05;         ///< attraction to local centre of mass
  double rho_a = 2.0;      ///< sheep-sheep repulsion weight
  double rho_s = 1.0;      ///< shepherd repulsion weight
  double e = 0.3;          ///< noise weight
  double delta = 1.0;      ///< model units per tick when fleeing
  double delta_graze = 1.0;///< model units per grazing step (taken with probability p)
  double p_graze = 0.05;   ///< probability of a grazing step when no shepherd is near
  double wander_speed = 0.3;  ///< m/s, speed of the `wander` behaviour

  template <class V>
  void describe(V& v) {
    v.field("scale", scale, "m", "metres per model length unit", Limits::positive());
    v.field("n_nearest", n_nearest, "", "neighbours in the local centre of mass", Limits::range(1, 1e6));
    v.field("ra", ra, "model", "sheep-sheep repulsion radius", Limits::positive());
    v.field("rs", rs, "model", "shepherd detection radius", Limits::positive());
    v.field("h", h, "", "inertia weight", Limits::nonNegative());
    v.field("c", c, "", "attraction weight toward local centre of mass", Limits::nonNegative());
    v.field("rho_a", rho_a, "", "sheep-sheep repulsion weight", Limits::nonNegative());
    v.field("rho_s", rho_s, "", "shepherd repulsion weight", Limits::nonNegative());
    v.field("e", e, "", "noise weight", Limits::nonNegative());
    v.field("delta", delta, "model/tick", "speed when a shepherd is within rs", Limits::positive());
    v.field("delta_graze", delta_graze, "model/tick", "grazing step length", Limits::nonNegative());
    v.field("p_graze", p_graze, "", "probability of a grazing step per tick", Limits::unit());
    v.field("wander_speed", wander_speed, "m/s", "speed of the wander behaviour", Limits::nonNegative());
  }
};

/// Shepherd behaviour parameters.
struct ShepherdParams {
  double speed = 1.0;        ///< m/s, cruising speed toward the assigned point
  double offset = 1.0;       ///< m, distance behind the flock's enclosing circle
  double goal_tolerance = 0.2;  ///< m, a target closer than this counts as reached

  template <class V>
  void describe(V& v) {
    v.field("speed", speed, "m/s", "cruising speed", Limits::positive());
    v.field("offset", offset, "m", "distance behind the flock's enclosing circle", Limits::nonNegative());
    v.field("goal_tolerance", goal_tolerance, "m", "distance at which a target counts as reached", Limits::positive());
  }
};

}  // namespace behaviors
