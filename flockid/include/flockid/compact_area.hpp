#pragma once
// Baseline: compact-area flock grouping (Lien, Bayazit, Sowell, Rodriguez & Amato,
// "Shepherding behaviors", ICRA 2004).

#include <cstdint>
#include <span>
#include <vector>

#include "flockid/types.hpp"

namespace flockid {

/// Lien et al.'s grouping: sheep are first grouped by visibility, then every group is split
/// until it is compact.
///
/// 1. Visibility groups: the connected components of the graph that links each observer to
///    every sheep it sees (sheep seen by the same observer, or by observers that share a sheep,
///    are one group). With no observers every sheep is in one group.
/// 2. A group of n sheep is compact when every member lies within its compact area, the
///    circle at the group's centroid with radius body_radius * sqrt(2n) * factor (distance
///    <= radius counts). A compact group is a flock. Otherwise the members inside the circle
///    form one new group and those outside are regrouped by visibility (step 1 restricted to
///    them); each new group is processed again. When no member lies inside (two clusters
///    around an empty centroid), the same circle is re-centred on the member nearest to the
///    centroid (lowest index on ties) and the members within it are the inside group. Every
///    split makes strictly smaller, non-empty groups, so the recursion ends (a single sheep
///    is always compact).
/// Worst case O(n^2) per group (a split can peel off one sheep at a time); it is a baseline.
class CompactAreaLabeller {
 public:
  /// Labels `points` into `labels` (same size): ids 0..K-1 in order of each flock's first
  /// point; a point no observer sees gets kUnseen. Returns K. `body_radius` in metres, > 0;
  /// `factor` is s (default 6 in the study's configuration).
  std::int32_t label(std::span<const Vec2> points, std::span<const Observer> observers,
                     double body_radius, double factor, std::span<std::int32_t> labels);

 private:
  void groupByVisibility(std::span<const std::int32_t> members, std::size_t observers);

  std::vector<std::int32_t> seen_start_, seen_by_;  // CSR: observers that see each point
  std::vector<std::int32_t> parent_;                // union-find over points + observers
  std::vector<std::int32_t> group_of_;              // scratch: root -> new group
  std::vector<std::vector<std::int32_t>> pending_;  // groups still to be checked
  std::vector<std::vector<std::int32_t>> spare_;    // recycled group vectors
};

}  // namespace flockid
