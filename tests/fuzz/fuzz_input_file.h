#pragma once
// The fuzzers feed the readers through files, as users do: each input is written to one
// scratch file of this process (in the temporary directory) and the reader opens it.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace avt::fuzz {

// The scratch file `name` of this process, holding exactly the `size` bytes at `data`.
inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("avt_fuzz_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return path;
}

}  // namespace avt::fuzz
