#pragma once
// SIGINT/SIGTERM set a flag that long loops poll, so they stop cleanly and keep their output.
namespace avt {

void install_interrupt_handler();
bool interrupted();

// Exit code of a command stopped by SIGINT/SIGTERM with its finished output kept: 128 + SIGINT,
// as shells report an interrupted program (beside kExitBadInput and kExitRuntimeFailure,
// engine/io/input_error.h).
inline constexpr int kExitInterrupted = 130;

}  // namespace avt
