#include "scenario/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace mast {

namespace {

const char* kind_of(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

InputFile read_input_file(const std::string& path, std::size_t max_bytes) {
  InputFile f;
  // O_NONBLOCK: opening a FIFO that has no writer returns at once instead of waiting
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int err = errno;
    f.problem = err == ENOENT || err == ENOTDIR ? InputFileProblem::kMissing
                : err == EISDIR                 ? InputFileProblem::kDirectory
                                                : InputFileProblem::kUnreadable;
    f.detail = std::strerror(err);
    return f;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    f.problem = InputFileProblem::kUnreadable;
    f.detail = std::strerror(errno);
  } else if (S_ISDIR(st.st_mode)) {
    f.problem = InputFileProblem::kDirectory;
  } else if (!S_ISREG(st.st_mode)) {
    f.problem = InputFileProblem::kNotRegular;
    f.detail = kind_of(st.st_mode);
  } else if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    f.problem = InputFileProblem::kTooLarge;
  }
  // read at most one byte past the limit (a file may grow while it is read)
  char buf[1 << 16];
  while (f.ok() && f.text.size() <= max_bytes) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      f.problem = InputFileProblem::kReadError;
      f.detail = std::strerror(errno);
      break;
    }
    if (n == 0) break;
    f.text.append(buf, static_cast<std::size_t>(n));
  }
  if (f.ok() && f.text.size() > max_bytes) f.problem = InputFileProblem::kTooLarge;
  if (!f.ok()) f.text.clear();
  ::close(fd);
  return f;
}

}  // namespace mast
