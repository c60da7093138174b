#pragma once
// Exit codes of every `vtp` subcommand, so that scripts and tests can rely on them.

namespace vtp::cli {

inline constexpr int kExitOk = 0;
// `vtp compare`: the images differ by more than the threshold.
inline constexpr int kExitDifferent = 1;
// Any error: bad usage, a missing or malformed file, an image size mismatch.
inline constexpr int kExitError = 2;
// `vtp plan`: the query has no path (status "no_path"; the JSON is printed all the same).
inline constexpr int kExitNoPath = 3;
// `vtp plan`: an internal error: a path failed its certification (static clearance or the
// domain, or an obstacle with the conservative hull strategy at one time). Always a bug;
// the JSON ("status": "internal_error") and the message carry the numbers.
inline constexpr int kExitInternal = 4;
// `vtp plan`: the path meets an obstacle ("status": "obstacle_hit"): the known risk of the
// non-conservative strategies (thesis, regions13, sphere, segment) and of obstacles that move
// between replans in a flight. Static clearance is certified all the same.
inline constexpr int kExitObstacleHit = 5;

}  // namespace vtp::cli
