#pragma once
// An exclusive lock on an output directory, so that two processes never write one campaign
// (or one replay) at once: flock(2) on DIR/mast.lock, which holds the holder's PID and host.
// The kernel releases a flock when its holder dies, so the lock of a dead process (SIGKILL, a
// power cut) is stale and simply taken over; a clean release removes the file.

#include <stdexcept>
#include <string>

namespace mast {

/// The lock file's name in a locked directory.
inline constexpr const char* kLockFileName = "mast.lock";

/// Another live process holds the directory's lock.
class DirLockedError : public std::runtime_error {
 public:
  DirLockedError(const std::string& what, long holder_pid)
      : std::runtime_error(what), holder_pid_(holder_pid) {}
  /// The holder's PID (0 when the lock file did not say).
  long holder_pid() const { return holder_pid_; }

 private:
  long holder_pid_;
};

/// Holds the exclusive lock on a directory from acquire until destruction (or release).
class DirLock {
 public:
  DirLock() = default;
  /// Creates dir (and its parents) if missing and takes its lock at once, without waiting.
  /// Throws DirLockedError naming the holder's PID when a live process holds it, and
  /// std::runtime_error when the directory or the lock file cannot be made.
  static DirLock acquire(const std::string& dir);
  DirLock(DirLock&& o) noexcept;
  DirLock& operator=(DirLock&& o) noexcept;
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;
  ~DirLock();
  /// Removes the lock file and releases the lock; a no-op when not held.
  void release();
  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
  std::string path_;
};

/// Throws DirLockedError when a live process holds dir's lock (a directory that is read, as
/// merge's shards: a campaign still writing it is refused). A directory without a lock file
/// is free.
void check_dir_unlocked(const std::string& dir);

/// In a child process right after fork: closes the descriptors of the locks this process holds,
/// so that a worker never keeps its parent's lock alive.
void close_dir_locks_after_fork();

}  // namespace mast
