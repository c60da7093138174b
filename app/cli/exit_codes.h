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

}  // namespace vtp::cli
