#pragma once
// Helpers of the campaign tests that start `mast` in the background: a process group of its
// own, the processes alive in it, rows seen in a runs.csv.

#include <dirent.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "test_support.hpp"

namespace mast::test {

/// Starts `mast ARGS` (quoted for the shell) in a process group of its own, stdout and stderr
/// to err_file; returns its PID (= the group's id: the shell execs mast).
inline pid_t start_mast(const std::string& args, const std::filesystem::path& err_file) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    const std::string cmd = "exec " + sh_quote(MAST_CLI_PATH) + " " + args + " </dev/null >" +
                            sh_quote(err_file.string()) + " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  if (pid > 0) setpgid(pid, pid);
  return pid;
}

/// The PIDs of the live (not zombie) processes of process group pgid, from /proc.
inline std::vector<pid_t> live_processes_of_group(pid_t pgid) {
  std::vector<pid_t> out;
  DIR* d = opendir("/proc");
  if (d == nullptr) return out;
  while (const dirent* e = readdir(d)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0) continue;
    std::ifstream in("/proc/" + std::string(e->d_name) + "/stat");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // pid (comm) state ppid pgrp ...: comm may hold spaces, so read after the last ')'
    const auto close = text.rfind(')');
    if (close == std::string::npos) continue;
    char state = 0;
    long ppid = 0, pgrp = 0;
    if (std::sscanf(text.c_str() + close + 1, " %c %ld %ld", &state, &ppid, &pgrp) != 3) continue;
    if (pgrp == pgid && state != 'Z' && state != 'X') out.push_back(pid);
  }
  closedir(d);
  return out;
}

/// Lines in a file (0 when it is missing).
/// The live processes (not zombies) whose command line has an argument containing needle.
inline std::vector<pid_t> live_processes_with_arg(const std::string& needle) {
  std::vector<pid_t> out;
  DIR* d = opendir("/proc");
  if (d == nullptr) return out;
  while (const dirent* e = readdir(d)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0 || pid == getpid()) continue;
    std::ifstream in("/proc/" + std::string(e->d_name) + "/cmdline");
    const std::string args((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (args.find(needle) != std::string::npos) out.push_back(pid);  // empty for a zombie
  }
  closedir(d);
  return out;
}

inline std::size_t lines_in(const std::filesystem::path& p) {
  std::size_t n = 0;
  for (char c : read_text(p)) n += c == '\n';
  return n;
}

/// Waits (up to timeout_s) until runs.csv in dir has at least n lines; returns the lines seen.
inline std::size_t wait_for_lines(const std::filesystem::path& runs_csv, std::size_t n,
                                  double timeout_s = 60.0) {
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t seen = 0;
  while ((seen = lines_in(runs_csv)) < n &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < timeout_s)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return seen;
}

}  // namespace mast::test
