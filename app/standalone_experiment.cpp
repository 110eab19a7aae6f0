#include "standalone_experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "flockid/scene_generator.hpp"

namespace herdsim::app {

flockid::PointLabelConfig standaloneConfig(flockid::Method method) {
  flockid::PointLabelConfig config = flockid::SceneConfig{}.truth;
  config.method = method;
  return config;
}

std::vector<StandaloneRow> runStandalone(const StandaloneOptions& options) {
  std::vector<StandaloneRow> rows;
  flockid::PointLabeller labeller;
  flockid::PointLabels labels;
  std::vector<double> times;
  for (const int size : options.sizes) {
    for (int set = 0; set < options.sets; ++set) {
      const flockid::Scene scene = flockid::generateScene(size, set, options.seed);
      for (const flockid::Method method : options.methods) {
        const flockid::PointLabelConfig config = standaloneConfig(method);
        // Median of several calls: single calls on scenes this small are at the clock's
        // resolution and at the mercy of the first cache miss.
        times.clear();
        for (int r = 0; r < std::max(1, options.repeats); ++r) {
          const auto start = std::chrono::steady_clock::now();
          labeller.label(scene.sheep, scene.observers, config, labels);
          times.push_back(std::chrono::duration<double, std::micro>(
                              std::chrono::steady_clock::now() - start).count());
        }
        std::nth_element(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(times.size() / 2),
                         times.end());
        StandaloneRow row;
        row.size = size;
        row.set = set;
        row.method = method;
        row.metrics = flockid::comparePartitions(scene.truth, labels.flock_of);
        row.time_us = times[times.size() / 2];
        rows.push_back(std::move(row));
      }
    }
  }
  return rows;
}

std::string standaloneCsv(const std::vector<StandaloneRow>& rows) {
  std::ostringstream out;
  out.precision(10);
  out << "size,set,method,sheep,observed,actual_flocks,detected_flocks,correct_flocks,"
         "flock_accuracy,strict_flock_accuracy,member_accuracy,strict_member_accuracy,"
         "exact_match,ari,ari_observed,mean_precision,mean_recall,time_us\n";
  for (const StandaloneRow& r : rows) {
    const flockid::PartitionMetrics& m = r.metrics;
    out << r.size << ',' << r.set << ',' << flockid::methodName(r.method) << ',' << m.sheep << ','
        << m.observed << ',' << m.actual_flocks << ',' << m.detected_flocks << ','
        << m.correct_flocks << ',' << m.flock_accuracy << ',' << m.strict_flock_accuracy << ','
        << m.member_accuracy << ',' << m.strict_member_accuracy << ',' << (m.exact_match ? 1 : 0)
        << ',' << m.adjusted_rand << ',' << m.adjusted_rand_observed << ',' << m.mean_precision
        << ',' << m.mean_recall << ',' << r.time_us << '\n';
  }
  return out.str();
}

Spread spreadOf(const std::vector<double>& values) {
  Spread s;
  if (values.empty()) return s;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double sq = 0.0;
  for (const double v : values) sq += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(sq / static_cast<double>(values.size()));
  return s;
}

std::string standaloneSummaryCsv(const std::vector<StandaloneRow>& rows) {
  struct Column {
    const char* name;
    double (*get)(const StandaloneRow&);
  };
  static const Column columns[] = {
      {"flock_accuracy", [](const StandaloneRow& r) { return r.metrics.flock_accuracy; }},
      {"strict_flock_accuracy", [](const StandaloneRow& r) { return r.metrics.strict_flock_accuracy; }},
      {"member_accuracy", [](const StandaloneRow& r) { return r.metrics.member_accuracy; }},
      {"strict_member_accuracy", [](const StandaloneRow& r) { return r.metrics.strict_member_accuracy; }},
      {"correct_flocks", [](const StandaloneRow& r) { return double(r.metrics.correct_flocks); }},
      {"actual_flocks", [](const StandaloneRow& r) { return double(r.metrics.actual_flocks); }},
      {"detected_flocks", [](const StandaloneRow& r) { return double(r.metrics.detected_flocks); }},
      {"ari", [](const StandaloneRow& r) { return r.metrics.adjusted_rand; }},
      {"time_us", [](const StandaloneRow& r) { return r.time_us; }},
  };
  std::ostringstream out;
  out.precision(10);
  out << "size,method,scenes";
  for (const Column& c : columns) {
    for (const char* stat : {"mean", "min", "max", "std"}) out << ',' << c.name << '_' << stat;
  }
  out << '\n';
  // Groups in first-appearance order (sizes as run, methods as given).
  std::vector<std::pair<int, flockid::Method>> groups;
  for (const StandaloneRow& r : rows) {
    const std::pair<int, flockid::Method> key{r.size, r.method};
    if (std::find(groups.begin(), groups.end(), key) == groups.end()) groups.push_back(key);
  }
  for (const auto& [size, method] : groups) {
    std::vector<const StandaloneRow*> members;
    for (const StandaloneRow& r : rows) {
      if (r.size == size && r.method == method) members.push_back(&r);
    }
    out << size << ',' << flockid::methodName(method) << ',' << members.size();
    for (const Column& c : columns) {
      std::vector<double> values;
      for (const StandaloneRow* r : members) values.push_back(c.get(*r));
      const Spread s = spreadOf(values);
      out << ',' << s.mean << ',' << s.min << ',' << s.max << ',' << s.std;
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace herdsim::app
