#pragma once
// SIGINT/SIGTERM set a flag that long loops poll, so they stop cleanly and keep their output.
namespace avt {

void install_interrupt_handler();
bool interrupted();

}  // namespace avt
