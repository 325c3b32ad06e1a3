// Test helpers for starting and stopping servers and peer processes by their own PID.
// Nothing here uses a process-group or name-based kill: a child is stopped with
// kill(pid, SIGINT) (what roscore and the LCM hub expect), then SIGKILL after a grace period,
// and always reaped. The destructor stops a child that is still running, so a failing test
// (an exception or a failed ASSERT unwinding the fixture) does not leak servers.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace holdwatch::test_support {

// A fresh directory under $TMPDIR (or /tmp), removed recursively by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A TCP port on 127.0.0.1 that was free a moment ago (bind to port 0, read it, close).
int freeTcpPort();
// True once something accepts TCP connections on 127.0.0.1:port.
bool waitForTcpPort(int port, std::chrono::milliseconds timeout);

class ChildProcess {
 public:
  ChildProcess() = default;
  // Starts argv[0] (looked up in PATH) with the current environment plus `env`, stdout and
  // stderr appended to `log_file`. Throws std::runtime_error if it cannot be started.
  ChildProcess(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
               const std::string& log_file);
  ~ChildProcess();
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running();
  // Waits for the child to exit by itself; its exit code, or -1 on timeout (still running),
  // or 128 + signal when killed by a signal.
  int waitExit(std::chrono::milliseconds timeout);
  // kill(pid, SIGINT), wait up to `grace`, then SIGKILL; returns the exit status as waitExit.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(10000));
  const std::string& logFile() const { return log_file_; }
  std::string logTail(std::size_t max_chars = 4000) const;

 private:
  pid_t pid_ = -1;
  int status_ = -1;
  std::string log_file_;
};

}  // namespace holdwatch::test_support
