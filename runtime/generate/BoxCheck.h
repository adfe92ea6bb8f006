// BoxCheck: the BOX model domain (LANGUAGE.md §3 BOX): particles created outside it are an
// error; particles whose centre leaves it during a run are found here so that the engine can
// remove, count and report them (docs/generation.md "BOX").
//
// The box is closed: a centre exactly on its edge is inside. A NaN centre is neither inside
// nor outside here: it is an instability, which the engine's guard reports instead.
#pragma once

#include "select/InputError.h"

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace vbox {

/// BOX left right bottom height, as bounds in m.
struct ModelBox {
  double left = 0, right = 0, bottom = 0, top = 0;
};

/// BOX from its script form (`height` is top - bottom). Checks finite values, left < right,
/// height > 0.
std::optional<InputError> makeModelBox(double left, double right, double bottom, double height,
                                       ModelBox& out);

/// Is the centre (x, y) outside the closed box (false for NaN)?
inline bool outsideBox(const ModelBox& box, double x, double y) {
  return x < box.left || x > box.right || y < box.bottom || y > box.top;
}

/// Indices (ascending) of the particles whose centre is outside the box; `out` is cleared.
void findOutsideBox(const ModelBox& box, std::span<const double> x, std::span<const double> y,
                    std::vector<std::size_t>& out);

/// The particles [begin, x.size()) were just created by `command` (GEN, GLINE, BALL, LOAD, or
/// BOX itself for the particles existing when it is set): an error naming how many lie
/// outside and where the first is, or nothing.
std::optional<InputError> checkCreatedInsideBox(const ModelBox& box, std::span<const double> x,
                                                std::span<const double> y,
                                                std::span<const double> r, std::size_t begin,
                                                const char* command);

} // namespace vbox
