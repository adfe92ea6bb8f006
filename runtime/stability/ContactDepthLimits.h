// Overlap thresholds of the instability guard, shared by the contact kernels (which flag a
// runaway contact), the guard (which judges it) and the checker's predictions (PHYSICS §10).
#pragma once

namespace vbox {

/// A contact is deep past half the smaller radius (wall: the ball's radius); it is closing
/// fast when its overlap grows by more than a twentieth of that radius in one step (the
/// kernel's trigger). When the overlap plus one step's closing reaches a full radius, the
/// smaller ball's centre reaches the other ball's surface within the step (a wall's line: it
/// passes the one-sided wall next): no contact law means anything there, whatever the load.
inline constexpr double kDeepOverlapRatio = 0.5;
inline constexpr double kFastClosingRatio = 0.05;
inline constexpr double kCrossingOverlapRatio = 1.0;

} // namespace vbox
