// Exit codes of both programs.
#pragma once

namespace fastrt {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;      // internal error
inline constexpr int kExitBadInput = 2;     // scene, options, output paths, checkpoint
inline constexpr int kExitInterrupted = 3;  // signal: checkpoint flushed, resumable

}  // namespace fastrt
