#pragma once
// Figures of the experiments, drawn by gnuplot (Debian's gnuplot-nox) from a generated
// script and data files. CSV stays the primary output: without gnuplot the figures are
// skipped and reported as such.

#include <filesystem>
#include <string>
#include <vector>

#include "compare_runs.hpp"
#include "standalone_experiment.hpp"

namespace herdsim::app {

/// One figure the experiment asked for.
struct Figure {
  std::string name;   ///< file name, e.g. fig6-flock-accuracy.png
  std::string title;  ///< what it shows
  bool made = false;  ///< false when gnuplot is missing or failed
  std::string note;   ///< why it was skipped, when it was
};

/// Path of the gnuplot executable on PATH, or empty when there is none.
std::filesystem::path findGnuplot();

/// Writes the data and gnuplot script for Figs. 6-8 (and Fig. 9 when `compare` is non-empty)
/// into `dir` and runs gnuplot when available. `gnuplot` empty = skip drawing.
std::vector<Figure> makeFigures(const std::filesystem::path& dir, const std::filesystem::path& gnuplot,
                                const std::vector<StandaloneRow>& standalone,
                                const std::vector<RunComparison>& compare);

}  // namespace herdsim::app
