// File helpers: atomic writes (temporary file + rename), whole-file reads, content hashes.
#pragma once
#include <filesystem>
#include <string>

namespace jetgroove::common {

namespace fs = std::filesystem;

// Writes `content` to `path` atomically: a killed process never leaves a half-written file
// under the final name. Creates parent directories. Throws IoError.
void write_file_atomic(const fs::path& path, const std::string& content);

// Reads a whole file; throws IoError naming the file.
std::string read_file(const fs::path& path);

// A temporary sibling path for writers that need a file name (HDF5, VTK): write to tmp(),
// then commit() renames it to the final path. Destroyed uncommitted, it deletes the temporary.
class AtomicPath {
public:
  explicit AtomicPath(fs::path final_path);
  ~AtomicPath();
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;
  const fs::path& tmp() const { return tmp_; }
  const fs::path& final_path() const { return final_; }
  void commit();

private:
  fs::path final_, tmp_;
  bool committed_ = false;
};

// SHA-256 of bytes / of a file's content, as 64 lowercase hex digits.
std::string sha256_hex(const std::string& bytes);
std::string sha256_file(const fs::path& path);

}  // namespace jetgroove::common
