#include "servers.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace holdwatch::test_support {

RosCore::RosCore() : port_(freeTcpPort()) {
  std::filesystem::create_directories(dir_.path() + "/log");
  start();
}

void RosCore::stop() {
  process_.stop(std::chrono::milliseconds(10000));
}

void RosCore::start() {
  process_ =
      ChildProcess({"roscore", "-p", std::to_string(port_)}, env(), dir_.path() + "/roscore.log");
  if (!waitForTcpPort(port_, std::chrono::milliseconds(20000))) {
    const std::string log = process_.logTail();
    process_.stop();
    throw std::runtime_error("roscore did not come up on port " + std::to_string(port_) + ":\n" +
                             log);
  }
}

RosCore::~RosCore() {
  stop();
}

std::string RosCore::masterUri() const {
  return "http://127.0.0.1:" + std::to_string(port_);
}

std::map<std::string, std::string> RosCore::env() const {
  return {{"ROS_MASTER_URI", masterUri()},
          {"ROS_IP", "127.0.0.1"},
          {"ROS_HOME", dir_.path()},
          {"ROS_LOG_DIR", dir_.path() + "/log"}};
}

void RosCore::exportToThisProcess() const {
  for (const auto& [k, v] : env()) setenv(k.c_str(), v.c_str(), 1);
}

LcmHub::LcmHub(Kind kind) : kind_(kind), port_(freeTcpPort()) {
#ifndef HOLDWATCH_LCM_HUB
  kind_ = Kind::kJava;
#endif
  start();
}

void LcmHub::stop() {
  process_.stop(std::chrono::milliseconds(10000));
}

void LcmHub::start() {
  const std::string port = std::to_string(port_);
#ifdef HOLDWATCH_LCM_HUB
  if (kind_ == Kind::kHoldwatch) {
    process_ = ChildProcess({HOLDWATCH_LCM_HUB, "--port", port}, {}, dir_.path() + "/lcm_hub.log");
  }
#endif
  if (kind_ == Kind::kJava) {
    process_ = ChildProcess({"java", "-cp", "/usr/share/java/lcm.jar", "lcm.lcm.TCPService", port},
                            {}, dir_.path() + "/lcm_hub.log");
  }
  if (!waitForTcpPort(port_, std::chrono::milliseconds(20000))) {
    const std::string log = process_.logTail();
    process_.stop();
    throw std::runtime_error("LCM hub did not come up on port " + std::to_string(port_) + ":\n" +
                             log);
  }
}

LcmHub::~LcmHub() {
  stop();
}

std::string LcmHub::url() const {
  return "tcpq://127.0.0.1:" + std::to_string(port_);
}

}  // namespace holdwatch::test_support
