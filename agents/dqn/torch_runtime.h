#pragma once
// Process-wide LibTorch settings, applied once before the first network is built:
// - intra-op threads: an explicit request, else $AVT_TORCH_THREADS, else 1. One thread is the
//   default for acting: a batch-1 forward pass gains nothing from a second thread, and on a
//   shared 2-core machine the second thread waits for a busy core (measured 772 vs 184
//   decisions/s, agents/dqn/README.md). `avt train` asks for 2 unless told otherwise;
// - glibc keeps large freed blocks instead of returning them to the kernel. Torch allocates
//   and frees multi-megabyte activations every update; with glibc's default mmap threshold
//   each one page-faults afresh, which measured 10-40x slower per layer on these VMs
//   (agents/dqn/README.md, "CPU notes").
namespace avt {

// Applies the settings the first time it is called; later calls only change the thread count.
// threads <= 0 means the default ($AVT_TORCH_THREADS, else 1).
void configure_torch_runtime(int threads = 0);
// Applies the defaults unless configure_torch_runtime already ran.
void ensure_torch_runtime();
// Threads currently used for one operator.
int torch_threads();

}  // namespace avt
