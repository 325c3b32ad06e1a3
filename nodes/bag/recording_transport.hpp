// A Transport decorator that records: every message published through it (and, optionally, every
// message its subscriptions receive) is written to a BagSink, then handed to the wrapped
// transport unchanged. A node app runs on it exactly as on the transport it wraps, so recording
// needs no change in the apps:
//
//   RosBagWriter bag("voyage.bag");
//   bag.writeScene(scene_text);
//   RecordingTransport rec(bag);            // recording only: nothing is delivered anywhere
//   SimulatorApp sim(rec, scene, config);   // as fast as possible
//   sim.run(); sim.finish(); bag.close();
//
// With an inner transport (in-process bus, ROS, LCM, DDS) messages also go on to it; spin and
// subscriber queries are the inner transport's. Without one the endpoint is recording-only:
// spin runs nothing, waitForSubscribers() is true at once, and subscribe() throws
// std::logic_error (nothing could ever arrive).
//
// The sink is written on the publishing thread, inside publish(); an error of the sink
// (BagError) propagates out of publish(). Not thread-safe beyond what the sink is.
#pragma once

#include <chrono>
#include <string>

#include "nodes/bag/bag_sink.hpp"
#include "nodes/transport/transport.hpp"

namespace holdwatch::nodes::bag {

struct RecordingOptions {
  bool record_published = true;
  bool record_received = false;  // also what the subscriptions receive (inner transport only)
  // Record /diagnostics withoutWallTimes() (what is delivered is unchanged): recordings of one
  // scene are then the same bytes every run.
  bool drop_wall_times = false;
};

class RecordingTransport final : public transport::Transport {
 public:
  explicit RecordingTransport(BagSink& sink, transport::Transport* inner = nullptr,
                              const RecordingOptions& options = {});

  std::string name() const override;
  std::size_t spinOnce() override;
  std::size_t spinFor(std::chrono::nanoseconds timeout) override;
  bool waitForSubscribers(const std::string& topic, std::size_t count,
                          std::chrono::nanoseconds timeout) override;
  // Recording-only: published = messages recorded; else the inner transport's.
  transport::TransportStats stats() const override;
  std::uint64_t recorded() const { return recorded_; }

 private:
  using Qos = transport::Qos;
  template <class M>
  using Callback = transport::Callback<M>;
  HOLDWATCH_TRANSPORT_DECLARE_OVERRIDES()
  template <class M>
  void record(const std::string& topic, const M& m);
  template <class M>
  void advertiseT(const std::string& topic, Qos qos);
  template <class M>
  void publishT(const std::string& topic, Qos qos, const M& m);
  template <class M>
  void subscribeT(const std::string& topic, Qos qos, Callback<M> cb);

  BagSink& sink_;
  transport::Transport* inner_;
  RecordingOptions options_;
  std::uint64_t recorded_ = 0;
};

}  // namespace holdwatch::nodes::bag
