// BallCommand: BALL, one particle with a user-given id (LANGUAGE.md §3 BALL;
// docs/generation.md "BALL").
//
// Id rule: the particle's stable id is the BALL ID itself, so outputs that print ids show the
// user's number. An ID that some particle already has (a GEN, GLINE or LOAD particle took it
// from the running counter, or an earlier BALL) is an error naming the next free id; the
// engine then continues its counter above the largest id in use.
#pragma once

#include "select/InputError.h"

#include <cstdint>
#include <optional>
#include <span>

namespace vbox {

struct BallRequest {
  std::int64_t id = 0; // BALL ID, >= 0
  double x = 0, y = 0; // centre, m
  double radius = 0;   // RAD, m
};

/// Checks id >= 0 and not among `existingIds` (the stable ids of all particles), a finite
/// centre and RAD > 0.
std::optional<InputError> validateBall(const BallRequest& request,
                                       std::span<const std::uint64_t> existingIds);

} // namespace vbox
