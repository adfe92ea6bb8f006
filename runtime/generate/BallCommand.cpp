// BallCommand: validation of BALL (LANGUAGE.md §3 BALL); the id rule is in BallCommand.h.
#include "generate/BallCommand.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace vbox {

std::optional<InputError> validateBall(const BallRequest& req,
                                       std::span<const std::uint64_t> existingIds) {
  if (req.id < 0)
    return InputError{"BALL ID " + std::to_string(req.id) + " must not be negative"};
  if (!std::isfinite(req.x) || !std::isfinite(req.y))
    return InputError{"BALL X and Y must be finite numbers"};
  if (!std::isfinite(req.radius) || !(req.radius > 0))
    return InputError{"BALL RAD " + numberText(req.radius) + " must be a positive finite number"};
  const auto wanted = static_cast<std::uint64_t>(req.id);
  if (std::find(existingIds.begin(), existingIds.end(), wanted) != existingIds.end()) {
    const std::uint64_t next = *std::max_element(existingIds.begin(), existingIds.end()) + 1;
    return InputError{"BALL ID " + std::to_string(req.id) +
                      " is already the id of another particle; the next free id is " +
                      std::to_string(next)};
  }
  return std::nullopt;
}

} // namespace vbox
