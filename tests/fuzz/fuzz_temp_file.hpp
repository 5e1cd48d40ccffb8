// Helper for libFuzzer targets whose reader takes a path: writes the input bytes to a
// per-process temporary file with the extension the reader dispatches on.
#pragma once
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace jetgroove::fuzz {

inline std::filesystem::path write_temp_input(const uint8_t* data, size_t size, const std::string& extension) {
  // One file per process (libFuzzer -jobs runs separate processes), rewritten every input.
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("jetgroove_fuzz_" + std::to_string(::getpid()) + extension);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace jetgroove::fuzz
