#include "mc/scratch_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace mast {

namespace {

// an open, already unlinked file in dir (-1 and errno when it cannot be made)
int open_unlinked(const std::string& dir) {
  std::string name = (std::filesystem::path(dir) / ".mast_scratch.XXXXXX").string();
  std::vector<char> buf(name.begin(), name.end());
  buf.push_back('\0');
  const int fd = ::mkstemp(buf.data());
  if (fd >= 0) ::unlink(buf.data());
  return fd;
}

}  // namespace

ScratchFile::ScratchFile(const std::string& dir) : dir_(dir.empty() ? "." : dir) {
  fd_ = open_unlinked(dir_);
  if (fd_ >= 0) return;
  const int err = errno;
  std::error_code ec;
  const std::string tmp = std::filesystem::temp_directory_path(ec).string();
  if (!ec && tmp != dir_) {
    fd_ = open_unlinked(tmp);
    if (fd_ >= 0) {
      dir_ = tmp;
      return;
    }
  }
  throw std::runtime_error("cannot create a scratch file in " + dir_ + ": " + std::strerror(err));
}

ScratchFile::~ScratchFile() {
  if (fd_ >= 0) ::close(fd_);
}

void ScratchFile::write(std::uint64_t at, const double* values, size_t n) {
  const char* p = reinterpret_cast<const char*>(values);
  size_t left = n * sizeof(double);
  off_t off = static_cast<off_t>(at * sizeof(double));
  while (left > 0) {
    const ssize_t w = ::pwrite(fd_, p, left, off);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0)
      throw std::runtime_error("cannot write a scratch file in " + dir_ + ": " +
                               std::strerror(w < 0 ? errno : ENOSPC));
    p += w;
    off += w;
    left -= static_cast<size_t>(w);
  }
}

void ScratchFile::read(std::uint64_t at, double* values, size_t n) const {
  char* p = reinterpret_cast<char*>(values);
  size_t left = n * sizeof(double);
  off_t off = static_cast<off_t>(at * sizeof(double));
  while (left > 0) {
    const ssize_t r = ::pread(fd_, p, left, off);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0)
      throw std::runtime_error("cannot read a scratch file in " + dir_ + ": " +
                               (r < 0 ? std::strerror(errno) : "past its end"));
    p += r;
    off += r;
    left -= static_cast<size_t>(r);
  }
}

}  // namespace mast
