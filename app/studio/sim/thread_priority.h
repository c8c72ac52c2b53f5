#pragma once
// Lowers the calling thread's scheduling priority (Linux: nice is per thread, and threads it
// starts later, such as llvmpipe's rasterizer workers, inherit it). The simulation and the
// thumbnail worker call it so that, on a machine whose cores they fill (max speed), the UI
// thread still gets the CPU it needs for its frames.
namespace avt {

void lower_thread_priority();

}  // namespace avt
