// ErrorPlot: the PNG of `vboxc --study dt` (issue 6): error against run time, both on log
// scales, one labelled point per time-step level, drawn with cairo.
#pragma once

#include <string>
#include <vector>

namespace vbox::study {

struct PlotPoint {
  double runSeconds = 0; ///< x
  double error = 0;      ///< y (> 0; points with error 0, the reference run, are not drawn)
  std::string label;     ///< e.g. "DT 0.05 s"
};

struct PlotSeries {
  std::string name;      ///< legend text
  std::vector<PlotPoint> points;
};

/// Writes the plot; false with `why` when cairo cannot write the file or nothing is drawable.
bool writeErrorPlot(const std::string &path, const std::string &title, const std::string &yLabel,
                    const std::vector<PlotSeries> &series, std::string &why);

} // namespace vbox::study
