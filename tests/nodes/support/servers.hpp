// Middleware servers for integration tests, each on a free port on 127.0.0.1, each stopped by
// its own PID (kill -INT) in the destructor, also when the test fails.
//
//   RosCore core;                       // roscore -p <free port>, private ROS_HOME/ROS_LOG_DIR
//   core.masterUri();                   // "http://127.0.0.1:<port>"
//   core.env();                         // ROS_MASTER_URI, ROS_IP, ROS_HOME, ROS_LOG_DIR for
//   children LcmHub hub;                         // holdwatch_lcm_hub --port <port> (nodes/mains/),
//   or LcmHub hub(LcmHub::Kind::kJava);    // java -cp /usr/share/java/lcm.jar lcm.lcm.TCPService
//   <port> hub.url();                          // "tcpq://127.0.0.1:<port>" core.restart();
//   hub.restart();      // stop by PID, start again on the same port (fault tests)
// Both throw std::runtime_error (with the server's log) if the server is not up within 20 s.
#pragma once

#include <map>
#include <string>

#include "process.hpp"

namespace holdwatch::test_support {

class RosCore {
 public:
  RosCore();
  ~RosCore();
  int port() const { return port_; }
  std::string masterUri() const;
  std::map<std::string, std::string> env() const;
  // Also points this process's ROS variables at the core (before RosTransport is created).
  void exportToThisProcess() const;
  ChildProcess& process() { return process_; }
  void stop();
  void start();  // on the same port, after stop()
  void restart() {
    stop();
    start();
  }

 private:
  TempDir dir_;
  int port_ = 0;
  ChildProcess process_;
};

class LcmHub {
 public:
  // kHoldwatch: the project's hub when it was built (else the Java one); kJava: LCM's own.
  enum class Kind { kHoldwatch, kJava };
  explicit LcmHub(Kind kind = Kind::kHoldwatch);
  ~LcmHub();
  int port() const { return port_; }
  std::string url() const;
  Kind kind() const { return kind_; }
  ChildProcess& process() { return process_; }
  void stop();
  void start();  // on the same port, after stop()
  void restart() {
    stop();
    start();
  }

 private:
  TempDir dir_;
  Kind kind_;
  int port_ = 0;
  ChildProcess process_;
};

}  // namespace holdwatch::test_support
