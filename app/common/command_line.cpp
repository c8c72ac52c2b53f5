#include "app/common/command_line.h"

#include <cstdio>
#include <exception>

#include "engine/io/input_error.h"

namespace avt {

int run_command_line(CLI::App& app, int argc, char** argv, const std::function<int()>& run_chosen) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  try {
    return run_chosen();
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "runtime error: %s\n", e.what());
    return kExitRuntimeFailure;
  }
}

}  // namespace avt
