#pragma once
// Helpers of the libFuzzer harnesses: the bytes as a file (the readers under test take paths),
// in a folder of this process's own that is removed at exit.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace inet::fuzz {

inline const std::filesystem::path& folder() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("inet-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(std::filesystem::temp_directory_path() / ("inet-fuzz-" + std::to_string(::getpid())), ec);
    });
    return d;
  }();
  return dir;
}

/// Writes the input to FOLDER/name and returns its path.
inline std::string asFile(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path = (folder() / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace inet::fuzz
