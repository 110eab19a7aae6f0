#include "flockid/compact_area.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flockid/split_mix.hpp"

namespace flockid {
namespace {

std::vector<std::int32_t> compact(const std::vector<Vec2>& p, const std::vector<Observer>& o, double body,
                                  double factor, std::int32_t* count = nullptr) {
  CompactAreaLabeller labeller;
  std::vector<std::int32_t> labels(p.size(), -7);
  const std::int32_t k = labeller.label(p, o, body, factor, labels);
  if (count) *count = k;
  return labels;
}

// Two unit squares of 4 sheep, 100 m apart.
const std::vector<Vec2> kTwoSquares{{0, 0}, {1, 0}, {0, 1}, {1, 1}, {100, 0}, {101, 0}, {100, 1}, {101, 1}};

TEST(CompactArea, CompactGroupIsOneFlock) {
  // n = 4, body 0.5, s = 6: r = 0.5 * sqrt(8) * 6 = 8.49 around (0.5, 0.5); all within 0.71.
  std::int32_t k = 0;
  EXPECT_EQ(compact({{0, 0}, {1, 0}, {0, 1}, {1, 1}}, {}, 0.5, 6.0, &k), (std::vector<std::int32_t>{0, 0, 0, 0}));
  EXPECT_EQ(k, 1);
}

TEST(CompactArea, EmptyCentroidIsRecentredOnTheNearestMember) {
  // One observer sees all 8: r = 0.5 * sqrt(16) * 6 = 12 around (50.5, 0.5) holds nobody.
  // Re-centred on sheep 1 (nearest, lowest index among four ties at 49.5 m), the circle holds
  // the first square; the second is regrouped and is compact on its own.
  const std::vector<Observer> all{{{50, 0}, 100.0}};
  EXPECT_EQ(compact(kTwoSquares, all, 0.5, 6.0), (std::vector<std::int32_t>{0, 0, 0, 0, 1, 1, 1, 1}));
}

TEST(CompactArea, MembersOutsideAreSplitOff) {
  // body 0.5, s = 1, n = 4: r = 0.5 * sqrt(8) = 1.414 around (0.5, 0); (2, 0) is 1.5 away.
  // Inside {0, 1, 2}: n = 3, r = 1.22 around (0, 0), compact. Outside {3}: a flock of one.
  EXPECT_EQ(compact({{0, 0}, {0.2, 0}, {-0.2, 0}, {2, 0}}, {}, 0.5, 1.0), (std::vector<std::int32_t>{0, 0, 0, 1}));
  // The boundary counts as inside: n = 2, r = 0.5 * 2 * 1 = 1, centroid (1, 0), both at 1.
  EXPECT_EQ(compact({{0, 0}, {2, 0}}, {}, 0.5, 1.0), (std::vector<std::int32_t>{0, 0}));
  EXPECT_EQ(compact({{0, 0}, {2.5, 0}}, {}, 0.5, 1.0), (std::vector<std::int32_t>{0, 1}));
}

TEST(CompactArea, GroupsFollowVisibility) {
  // Each square seen by its own observer: two visibility groups even with a huge factor.
  const std::vector<Observer> apart{{{0, 0}, 5.0}, {{100, 0}, 5.0}};
  EXPECT_EQ(compact(kTwoSquares, apart, 0.5, 100.0), (std::vector<std::int32_t>{0, 0, 0, 0, 1, 1, 1, 1}));
  // A third observer that sees a sheep of each joins the groups through its view; with
  // s = 100 (r = 200) the joined group is compact.
  std::vector<Observer> joined = apart;
  joined.push_back({{50, 0}, 50.0});
  EXPECT_EQ(compact(kTwoSquares, joined, 0.5, 100.0), (std::vector<std::int32_t>{0, 0, 0, 0, 0, 0, 0, 0}));
  // Unseen sheep take no part.
  EXPECT_EQ(compact({{0, 0}, {40, 0}, {0.5, 0}}, {{{0, 0}, 1.0}}, 0.5, 6.0),
            (std::vector<std::int32_t>{0, kUnseen, 0}));
}

TEST(CompactArea, EveryFlockEndsCompact) {
  // Property: each output flock lies within its own compact area.
  SplitMix64 rng(4);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Vec2> p(1 + rng.below(60));
    for (auto& q : p) q = Vec2{rng.uniform(0, 40), rng.uniform(0, 40)};
    const double body = 0.5, s = rng.uniform(0.5, 4.0);
    std::int32_t k = 0;
    const auto labels = compact(p, {}, body, s, &k);
    for (std::int32_t f = 0; f < k; ++f) {
      double cx = 0, cy = 0, n = 0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (labels[i] == f) {
          cx += p[i].x;
          cy += p[i].y;
          ++n;
        }
      }
      ASSERT_GT(n, 0);
      cx /= n;
      cy /= n;
      const double r = body * std::sqrt(2 * n) * s;
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (labels[i] == f) {
          EXPECT_LE(std::hypot(p[i].x - cx, p[i].y - cy), r * (1 + 1e-12));
        }
      }
    }
  }
}

}  // namespace
}  // namespace flockid
