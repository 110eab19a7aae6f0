// Names of flockid's enums as scenario files write them, from flockid's own name functions.

#include <array>

#include "field_kinds.hpp"

namespace sim {

namespace {

constexpr flockid::Method kAllMethods[] = {flockid::Method::Grid, flockid::Method::Exact,
                                           flockid::Method::CompactArea, flockid::Method::FlockBlobs,
                                           flockid::Method::PerceivedCentre};

}  // namespace

std::span<const Choice<flockid::Method>> choices(flockid::Method) {
  static const auto table = [] {
    std::array<Choice<flockid::Method>, std::size(kAllMethods)> t{};
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = {flockid::methodName(kAllMethods[i]), kAllMethods[i]};
    return t;
  }();
  return table;
}

std::span<const Choice<flockid::GridAlgorithm>> choices(flockid::GridAlgorithm) {
  static const auto table = [] {
    constexpr flockid::GridAlgorithm kAll[] = {flockid::GridAlgorithm::RunScan, flockid::GridAlgorithm::TwoPass};
    std::array<Choice<flockid::GridAlgorithm>, std::size(kAll)> t{};
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = {flockid::gridAlgorithmName(kAll[i]), kAll[i]};
    return t;
  }();
  return table;
}

}  // namespace sim
