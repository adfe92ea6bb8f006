// PLOT <id-y> <id-x> (LANGUAGE.md §3, the ZDEM extension): one history against another, drawn
// with cairo to DIR/plot_<id-y>_<id-x>.png at the end of the run (docs/outputs.md "PLOT").
#pragma once

#include "io/History.h"
#include "io/IoStatus.h"

#include <string>
#include <utility>
#include <vector>

namespace vbox::draw {

/// The (x, y) points of a PLOT: the values of `x` and `y` recorded at the same steps, in step
/// order (histories with different intervals meet at their common multiples).
std::vector<std::pair<double, double>> historyPoints(const io::History &y, const io::History &x);

/// "<dir>/plot_<yId>_<xId>.png".
std::string historyPlotFileName(const std::string &dir, int yId, int xId);

/// The PNG bytes of the plot: linear axes with round ticks around the data, the points joined
/// in step order, the histories' labels and units on the axes. The same histories give the
/// same bytes. Without common steps the axes carry a note saying so.
io::IoStatus renderHistoryPlot(const io::History &y, const io::History &x, std::string &png,
                               const std::string &pathForMessages);

/// renderHistoryPlot() written atomically to `path`.
io::IoStatus drawHistoryPlot(const io::History &y, const io::History &x, const std::string &path);

} // namespace vbox::draw
