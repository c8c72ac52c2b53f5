#pragma once
// A shared module of ours opened on first use (dlopen), so a heavy dependency (LibTorch,
// OpenCV's image codecs with GDAL behind them) is loaded only by the commands that need it.
// Looked for in $ENV_VAR, beside the executable, in its ../lib, beside the shared object this
// code is linked into (the Python module), and where the build put it.
//
// Failure policy: a module that cannot be found or opened is a std::runtime_error naming
// every path tried and why it failed.
#include <string>

namespace avt {

// The address of `symbol` in module `file_name` (e.g. "libavt_torch.so"); opens the module
// on the first call for that name and keeps it open for the life of the process.
void* lazy_module_symbol(const std::string& file_name, const std::string& env_var, const std::string& build_path,
                         const std::string& symbol);

}  // namespace avt
