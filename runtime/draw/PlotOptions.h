// What a picture shows and how big it is: vbox2jpg's options (manual chapter 6, LANGUAGE.md §8).
#pragma once

#include "draw/ColourTable.h"

#include <optional>
#include <string>

namespace vbox::draw {

/// vbox2jpg's options with its defaults. Lengths in m (the axes are labelled in km).
struct PlotOptions {
  std::optional<double> xmin, xmax, ymin, ymax; ///< plot window after the move; unset: 0 / from the data
  double xmove = 0, ymove = 0;                  ///< added to every coordinate before drawing
  double majorLocator = 10000, minorLocator = 1000; ///< tick spacing
  double fontSize = 9;                              ///< pt
  int dpi = 600;                                    ///< raster formats only
  double lineWidth = 0.8;                           ///< pt
  double pageSize = 14;                             ///< picture width, cm
  bool leftShow = true, rightShow = true, bottomShow = true, topShow = true;
  bool wallShow = true, surfaceShow = true, bondPlot = false;
  ColourTable colours = defaultColourTable();
  std::string caption; ///< printed above the plot, left (e.g. "step 46000   t = 2300 s"); empty: none
};

/// An empty string when the options make a picture, else what is wrong (a usage error, exit 2).
std::string checkPlotOptions(const PlotOptions &options);

} // namespace vbox::draw
