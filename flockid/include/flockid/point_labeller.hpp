#pragma once
// Flock identification on point sets: each sheep is a "pixel", the communication range
// is the neighbourhood, and only sheep within some observer's vision radius take part.

#include <cstdint>
#include <span>
#include <string_view>
#include <optional>
#include <vector>

#include "flockid/grid_labeller.hpp"
#include "flockid/types.hpp"

namespace flockid {

/// How flocks are found among the observed sheep.
enum class Method {
  Grid,             ///< the study's method: rasterise into cells, label the grid (8-conn default)
  Exact,            ///< neighbours iff distance <= comm_range; components via spatial hash
  CompactArea,      ///< Lien et al. 2004: visibility groups split by compact-area circles
  FlockBlobs,       ///< Harrison et al. 2010 (DEFORM): occupancy grid, cell = sheep diameter
  PerceivedCentre,  ///< Razali et al. 2010: one flock per observer, all sheep it sees
};

/// Name used in scenario files and on the command line ("grid", "exact", "compact-area",
/// "flock-blobs", "perceived-centre").
std::string_view methodName(Method method);
/// Parses a method name; std::nullopt when unknown.
std::optional<Method> parseMethod(std::string_view name);

/// Parameters of point labelling. Defaults follow the study.
struct PointLabelConfig {
  Method method = Method::Grid;
  double comm_range = 1.0;     ///< m, > 0: sheep communication range R
  double cell_size = 0.0;      ///< m, grid method cell size; 0 means comm_range
  Connectivity connectivity = Connectivity::Eight;  ///< grid method neighbourhood
  double body_radius = 0.5;    ///< m, sheep body radius (compact-area, flock-blobs)
  double compact_factor = 6.0; ///< compact-area radius factor s in r = body_radius*sqrt(2n)*s
};

/// One identified flock.
struct Flock {
  std::int32_t id = 0;       ///< 0..F-1, canonical: flocks ordered by smallest member index
  std::int32_t members = 0;  ///< number of sheep
  Vec2 centre;               ///< m, mean member position
  Circle enclosing;          ///< smallest enclosing circle of the members (Welzl)
};

/// Result of one labelling call.
struct PointLabels {
  std::vector<std::int32_t> flock_of;  ///< per input sheep: flock id, or kUnseen
  std::vector<Flock> flocks;           ///< indexed by flock id
};

/// Reusable point labeller: keeps its hash tables, grids and union-find buffers between
/// calls, so a shepherd calling it every control tick allocates nothing in steady state.
class PointLabeller {
 public:
  /// Labels `sheep` as seen by `observers` (empty span = every sheep observed) into `out`.
  /// Precondition: config validated (comm_range > 0, finite inputs); asserts otherwise.
  void label(std::span<const Vec2> sheep, std::span<const Observer> observers,
             const PointLabelConfig& config, PointLabels& out);

 private:
  struct Buffers;
  std::vector<std::int32_t> parent_;
  std::vector<std::int32_t> observed_;
  std::vector<std::uint8_t> cells_;
  std::vector<std::int32_t> cell_labels_;
  std::vector<std::int32_t> scratch_;
  GridLabeller grid_;
};

/// Smallest enclosing circle of `points` (Welzl's algorithm, expected linear time with a
/// deterministic shuffle). Empty input gives radius 0 at the origin.
Circle minEnclosingCircle(std::span<const Vec2> points);

}  // namespace flockid
