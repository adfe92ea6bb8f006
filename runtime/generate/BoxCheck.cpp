// BoxCheck: BOX creation errors and the particles that left the box (LANGUAGE.md §3 BOX).
#include "generate/BoxCheck.h"

#include <cassert>
#include <cmath>
#include <string>

namespace vbox {

std::optional<InputError> makeModelBox(double left, double right, double bottom, double height,
                                       ModelBox& out) {
  if (!std::isfinite(left) || !std::isfinite(right) || !std::isfinite(bottom) ||
      !std::isfinite(height))
    return InputError{"BOX bounds must be finite numbers"};
  if (!(left < right))
    return InputError{"BOX left " + numberText(left) + " must be below right " +
                      numberText(right)};
  if (!(height > 0))
    return InputError{"BOX height " + numberText(height) + " must be positive"};
  out = ModelBox{left, right, bottom, bottom + height};
  return std::nullopt;
}

void findOutsideBox(const ModelBox& box, std::span<const double> x, std::span<const double> y,
                    std::vector<std::size_t>& out) {
  assert(x.size() == y.size());
  out.clear();
  for (std::size_t i = 0; i < x.size(); ++i)
    if (outsideBox(box, x[i], y[i]))
      out.push_back(i);
}

std::optional<InputError> checkCreatedInsideBox(const ModelBox& box, std::span<const double> x,
                                                std::span<const double> y,
                                                std::span<const double> r, std::size_t begin,
                                                const char* command) {
  assert(x.size() == y.size() && x.size() == r.size() && begin <= x.size());
  std::size_t count = 0, first = 0;
  for (std::size_t i = x.size(); i-- > begin;)
    if (outsideBox(box, x[i], y[i])) {
      ++count;
      first = i;
    }
  if (count == 0)
    return std::nullopt;
  const std::string whose = std::string(command) == "BOX"
                                ? " already in the model"
                                : std::string(" made by ") + command;
  return InputError{std::to_string(count) + (count == 1 ? " particle" : " particles") + whose +
                    (count == 1 ? " has its" : " have their") + " centre outside BOX [" + numberText(box.left) + ", " +
                    numberText(box.right) + "] x [" + numberText(box.bottom) + ", " +
                    numberText(box.top) + "]; the first is at (" + numberText(x[first]) + " " +
                    numberText(y[first]) + ") with radius " + numberText(r[first])};
}

} // namespace vbox
