#include "pubsub_check.hpp"

#include <unistd.h>

#include <chrono>
#include <functional>

#include "peer_protocol.hpp"
#include "process.hpp"
#include "sample_messages.hpp"

namespace holdwatch::test_support {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::string uniquePrefix() {
  static int counter = 0;
  return "/t" + std::to_string(getpid()) + "_" + std::to_string(counter++);
}

namespace {

// Starts the peer, answers its hellos until `done()` or the timeout, then sends finish and
// reaps it. Returns an error text, empty on success.
std::string runPeer(tr::Transport& t, const PeerLaunch& launch, const PeerTopics& topics,
                    const std::vector<std::string>& mode_args, const std::function<bool()>& done,
                    std::chrono::seconds timeout) {
  bool hello = false;
  t.subscribe(topics.hello, [&](const pm::Clock&) { hello = true; });
  t.advertise(topics.start);
  t.advertise(topics.finish);

  std::vector<std::string> argv{HOLDWATCH_TRANSPORT_PEER};
  argv.insert(argv.end(), launch.transport_args.begin(), launch.transport_args.end());
  argv.insert(argv.end(), {"--prefix", topics.prefix});
  argv.insert(argv.end(), mode_args.begin(), mode_args.end());
  ChildProcess peer(argv, launch.env, launch.log_dir + "/transport_peer.log");

  std::string error;
  const auto deadline = Clock::now() + timeout;
  while (!done()) {
    if (Clock::now() > deadline) {
      error = "timed out waiting for the peer's messages";
      break;
    }
    if (!peer.running()) {
      error = "peer exited early with status " + std::to_string(peer.waitExit(0ms));
      break;
    }
    t.spinFor(20ms);
    if (hello) {
      hello = false;
      t.publish(topics.start, pm::Clock{0});
    }
  }
  const auto finish_deadline = Clock::now() + 10s;
  while (peer.running() && Clock::now() < finish_deadline) {
    t.publish(topics.finish, pm::Clock{0});
    t.spinFor(50ms);
  }
  const int rc = peer.stop(5000ms);
  if (error.empty() && rc != 0) error = "peer exit status " + std::to_string(rc);
  if (!error.empty()) error += "\n--- peer log ---\n" + peer.logTail();
  return error;
}

// roscpp numbers the messages of a publisher itself (header.seq), so the cross-transport checks
// compare everything but seq; the converter tests cover seq.
template <class T>
auto clearSeq(T& m, int) -> decltype(m.header.seq, void()) {
  m.header.seq = 0;
}
template <class T>
void clearSeq(T&, long) {}
template <class T>
bool sameButSeq(T a, T b) {
  clearSeq(a, 0);
  clearSeq(b, 0);
  return a == b;
}

template <class T>
struct Received {
  std::vector<T> messages;
  void attach(tr::Transport& t, const tr::Topic<T>& topic) {
    t.subscribe(topic, [this](const T& m) { messages.push_back(m); });
  }
};

template <class T>
void expectIntact(const Received<T>& r, const char* name, std::string& problems) {
  const T expected = sample<T>(kAllTypesSampleIndex);
  if (r.messages.empty()) {
    problems += std::string(name) + ": nothing arrived\n";
    return;
  }
  for (const auto& m : r.messages) {
    if (!sameButSeq(m, expected)) {
      problems += std::string(name) + ": content changed on the way\n";
      return;
    }
  }
}

}  // namespace

::testing::AssertionResult allTypesCross(tr::Transport& t, const PeerLaunch& launch) {
  const PeerTopics topics(uniquePrefix());
  Received<pm::Imu> imu;
  Received<pm::FluidPressure> pressure;
  Received<pm::DiagnosticArray> diagnostics;
  Received<pm::Clock> clock;
  Received<pm::CargoState> cargo_state;
  Received<pm::CargoForecast> forecast;
  Received<pm::StabilityWarning> warning;
  Received<pm::StabilityAck> ack;
  Received<pm::Truth> truth;
  imu.attach(t, topics.imu);
  pressure.attach(t, topics.pressure);
  diagnostics.attach(t, topics.diagnostics);
  clock.attach(t, topics.clock);
  cargo_state.attach(t, topics.cargo_state);
  forecast.attach(t, topics.forecast);
  warning.attach(t, topics.warning);
  ack.attach(t, topics.ack);
  truth.attach(t, topics.truth);

  // Reliable types exactly once; best-effort sensor data at least once (sent 20 times).
  auto done = [&] {
    return !imu.messages.empty() && !pressure.messages.empty() &&
           diagnostics.messages.size() == 1 && clock.messages.size() == 1 &&
           cargo_state.messages.size() == 1 && forecast.messages.size() == 1 &&
           warning.messages.size() == 1 && ack.messages.size() == 1 && truth.messages.size() == 1;
  };
  auto all_sensor = [&] {
    return done() && imu.messages.size() >= static_cast<std::size_t>(kSensorRepeats) &&
           pressure.messages.size() >= static_cast<std::size_t>(kSensorRepeats);
  };
  // Wait for every repeat of the sensor samples as well, but at most 1 s after the rest is in:
  // best effort may lose some.
  Clock::time_point complete{};
  auto finished = [&] {
    if (all_sensor()) return true;
    if (!done()) return false;
    if (complete == Clock::time_point{}) complete = Clock::now();
    return Clock::now() - complete > 1s;
  };
  const std::string error = runPeer(t, launch, topics, {"--mode", "all"}, finished, 15s);
  if (!error.empty()) return ::testing::AssertionFailure() << error;
  std::string problems;
  expectIntact(imu, "Imu", problems);
  expectIntact(pressure, "FluidPressure", problems);
  expectIntact(diagnostics, "DiagnosticArray", problems);
  expectIntact(clock, "Clock", problems);
  expectIntact(cargo_state, "CargoState", problems);
  expectIntact(forecast, "CargoForecast", problems);
  expectIntact(warning, "StabilityWarning", problems);
  expectIntact(ack, "StabilityAck", problems);
  expectIntact(truth, "Truth", problems);
  if (!problems.empty()) return ::testing::AssertionFailure() << problems;
  return ::testing::AssertionSuccess()
         << "imu x" << imu.messages.size() << ", pressure x" << pressure.messages.size();
}

::testing::AssertionResult reliableImuStream(tr::Transport& t, const PeerLaunch& launch, int count,
                                             double* seconds) {
  const PeerTopics topics(uniquePrefix());
  std::vector<pm::Imu> got;
  got.reserve(static_cast<std::size_t>(count));
  Clock::time_point first{}, last{};
  t.subscribe(topics.imu_reliable, [&](const pm::Imu& m) {
    last = Clock::now();
    if (got.empty()) first = last;
    got.push_back(m);
  });
  const std::string error = runPeer(
      t, launch, topics, {"--mode", "imu", "--count", std::to_string(count)},
      [&] { return got.size() >= static_cast<std::size_t>(count); }, 30s);
  if (seconds) *seconds = std::chrono::duration<double>(last - first).count();
  if (!error.empty()) {
    return ::testing::AssertionFailure() << error << "\nreceived " << got.size() << " of " << count;
  }
  if (got.size() != static_cast<std::size_t>(count)) {
    return ::testing::AssertionFailure() << "received " << got.size() << " of " << count;
  }
  for (int i = 0; i < count; ++i) {
    if (!sameButSeq(got[static_cast<std::size_t>(i)], sample<pm::Imu>(i))) {
      return ::testing::AssertionFailure() << "message " << i << " lost, reordered or changed";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace holdwatch::test_support
