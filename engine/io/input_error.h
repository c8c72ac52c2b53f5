#pragma once
// A user's mistake (bad scene file, flag, mesh or checkpoint). The CLI turns it into
// one clear message and exit code 2; it must never crash the program.
#include <stdexcept>
#include <string>

namespace avt {

class InputError : public std::runtime_error {
 public:
  // file: the offending file (or "command line"); field: JSON path or flag name.
  InputError(std::string file, std::string field, const std::string& message)
      : std::runtime_error(file + (field.empty() ? "" : ": " + field) + ": " + message),
        file_(std::move(file)),
        field_(std::move(field)),
        reason_(message) {}

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }  // the message without file and field

 private:
  std::string file_;
  std::string field_;
  std::string reason_;
};

// Exit code for bad input, per DESIGN.md §Error handling.
inline constexpr int kExitBadInput = 2;
// Exit code for runtime failures.
inline constexpr int kExitRuntimeFailure = 1;

}  // namespace avt
