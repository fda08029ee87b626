#include "mc/dir_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

namespace mast {

namespace fs = std::filesystem;

namespace {

// the descriptors (+ 1; 0 is a free slot) of the locks held by this process:
// close_dir_locks_after_fork reads them in a child, where no mutex may be taken
constexpr int kMaxLocks = 64;
std::atomic<int> g_lock_fds[kMaxLocks];

void register_fd(int fd) {
  for (auto& f : g_lock_fds) {
    int expected = 0;
    if (f.compare_exchange_strong(expected, fd + 1)) return;
  }
}

void unregister_fd(int fd) {
  for (auto& f : g_lock_fds) {
    int expected = fd + 1;
    if (f.compare_exchange_strong(expected, 0)) return;
  }
}

std::string host_name() {
  char h[256] = {};
  if (gethostname(h, sizeof h - 1) != 0) return "?";
  return h;
}

// "PID HOST" from a lock file; pid 0 if it says nothing yet
long read_holder(const std::string& path, std::string& host) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char buf[320] = {};
  const ssize_t n = read(fd, buf, sizeof buf - 1);
  close(fd);
  if (n <= 0) return 0;
  char* end = nullptr;
  const long pid = std::strtol(buf, &end, 10);
  if (end == buf || pid <= 0) return 0;
  while (*end == ' ') ++end;
  host.assign(end, std::strcspn(end, "\n"));
  return pid;
}

[[noreturn]] void throw_locked(const std::string& dir, const std::string& path) {
  // the holder writes its PID right after taking the lock: give it a moment
  std::string host;
  long pid = 0;
  for (int i = 0; i < 50 && pid == 0; ++i) {
    pid = read_holder(path, host);
    if (pid == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const std::string who = pid > 0 ? "process PID " + std::to_string(pid) +
                                        (host.empty() ? "" : " on " + host)
                                  : "another process";
  throw DirLockedError(dir + " is in use: locked by " + who + " (" + path +
                           "); wait for it to finish or stop it",
                       pid);
}

}  // namespace

DirLock DirLock::acquire(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("cannot create the directory " + dir);
  const std::string path = (fs::path(dir) / kLockFileName).string();
  // a holder removes the file when it releases: a lock taken on a file that was removed in the
  // meantime is not the directory's lock, so take it again on the file now at the path
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw std::runtime_error("cannot create the lock file " + path + ": " + std::strerror(errno));
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      close(fd);
      if (e == EWOULDBLOCK) throw_locked(dir, path);
      throw std::runtime_error("cannot lock " + path + ": " + std::strerror(e));
    }
    struct stat held {}, now {};
    if (fstat(fd, &held) != 0 || stat(path.c_str(), &now) != 0 || held.st_ino != now.st_ino ||
        held.st_dev != now.st_dev) {
      close(fd);
      continue;
    }
    // the holder: PID and host, for a process that is refused
    const std::string text = std::to_string(static_cast<long>(getpid())) + " " + host_name() + "\n";
    if (ftruncate(fd, 0) != 0 || pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
      close(fd);
      throw std::runtime_error("cannot write the lock file " + path);
    }
    DirLock l;
    l.fd_ = fd;
    l.path_ = path;
    register_fd(fd);
    return l;
  }
  throw std::runtime_error("cannot take the lock " + path + " (it keeps being replaced)");
}

DirLock::DirLock(DirLock&& o) noexcept : fd_(o.fd_), path_(std::move(o.path_)) { o.fd_ = -1; }

DirLock& DirLock::operator=(DirLock&& o) noexcept {
  if (this != &o) {
    release();
    fd_ = o.fd_;
    path_ = std::move(o.path_);
    o.fd_ = -1;
  }
  return *this;
}

DirLock::~DirLock() { release(); }

void DirLock::release() {
  if (fd_ < 0) return;
  // removed while still held: a process that opened the old file finds it replaced and retries
  unlink(path_.c_str());
  unregister_fd(fd_);
  close(fd_);
  fd_ = -1;
}

void check_dir_unlocked(const std::string& dir) {
  const std::string path = (fs::path(dir) / kLockFileName).string();
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;  // no lock file: nobody holds it
  const bool busy = flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  close(fd);
  if (busy) throw_locked(dir, path);
}

void close_dir_locks_after_fork() {
  for (auto& f : g_lock_fds) {
    const int fd = f.load() - 1;
    if (fd >= 0) close(fd);
  }
}

}  // namespace mast
