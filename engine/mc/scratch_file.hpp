#pragma once
// A scratch file of doubles: an unnamed temporary file (created in a directory and unlinked at
// once, so nothing is left behind even after a crash) that holds arrays of doubles written and
// read at offsets. The campaign summary keeps its columns here instead of in memory
// (mc/runs_numbers.hpp): what the file holds lives in the page cache, not in the process.

#include <cstddef>
#include <cstdint>
#include <string>

namespace mast {

class ScratchFile {
 public:
  /// Creates the file in dir (in std::filesystem::temp_directory_path() when dir cannot hold
  /// one). Throws std::runtime_error when neither can.
  explicit ScratchFile(const std::string& dir);
  ~ScratchFile();
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  /// Writes n values at value offset `at` (in doubles: byte 8 * at). Throws on an I/O error
  /// (a full disk), naming the directory.
  void write(std::uint64_t at, const double* values, size_t n);
  /// Reads n values at value offset `at`, which must have been written. Throws on an I/O error.
  void read(std::uint64_t at, double* values, size_t n) const;
  /// The directory the file was created in.
  const std::string& dir() const { return dir_; }

 private:
  int fd_ = -1;
  std::string dir_;
};

}  // namespace mast
