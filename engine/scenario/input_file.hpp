#pragma once
// Reading an input file (a scenario, an AOCS timeline) safely: only a regular file, and at
// most one byte past a size limit, so that a FIFO without a writer, a device or an endless
// stream can neither hang nor exhaust the reader.

#include <cstddef>
#include <string>

namespace mast {

/// Why an input file could not be read.
enum class InputFileProblem {
  kNone,
  /// No such file.
  kMissing,
  /// A directory.
  kDirectory,
  /// A FIFO, socket or device (detail says which).
  kNotRegular,
  /// It exists but cannot be opened (detail: the system's reason).
  kUnreadable,
  /// More than max_bytes.
  kTooLarge,
  /// A read failed half-way (detail: the system's reason).
  kReadError,
};

struct InputFile {
  InputFileProblem problem = InputFileProblem::kNone;
  /// "a FIFO", "a character device", ... (kNotRegular), or strerror (kUnreadable, kReadError).
  std::string detail;
  /// The file's bytes (kNone).
  std::string text;
  bool ok() const { return problem == InputFileProblem::kNone; }
};

/// Reads path if it is a regular file of at most max_bytes. The file is opened without
/// blocking (a FIFO with no writer is refused at once, not waited for) and checked on the open
/// descriptor, so it cannot be swapped between the check and the read.
InputFile read_input_file(const std::string& path, std::size_t max_bytes);

}  // namespace mast
