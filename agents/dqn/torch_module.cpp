#include "agents/dqn/torch_module.h"

#include "engine/io/lazy_module.h"

namespace avt {

namespace {

TorchModule* open_torch_module() {
  using Entry = TorchModule* (*)();
  const auto entry = reinterpret_cast<Entry>(
      lazy_module_symbol("libavt_torch.so", "AVT_TORCH_MODULE", AVT_TORCH_MODULE_BUILD_PATH, "avt_torch_module"));
  return entry();
}

}  // namespace

TorchModule& torch_module() {
  static TorchModule* const module = open_torch_module();
  return *module;
}

}  // namespace avt
