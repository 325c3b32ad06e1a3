// The predictor's side of the in-process bus for the bridge node's app tests, reduced to its
// alert manager: publishes changed alerts as PredictorApp does (PredictorApp::to_warning) and
// applies /stability/ack to the manager (PredictorApp::to_core).
#pragma once

#include <memory>
#include <vector>

#include "nodes/messages.hpp"
#include "nodes/predictor_app.hpp"
#include "nodes/transport/inprocess_transport.hpp"
#include "sim_core/predictor/alert_manager.hpp"

namespace holdwatch::bridge::test {

namespace msg = nodes::msg;
namespace tr = nodes::transport;

struct PredictorSide {
  explicit PredictorSide(const std::shared_ptr<tr::InProcessBus>& bus) : endpoint(bus) {
    endpoint.advertise(tr::topics::stabilityWarning());
    endpoint.subscribe(tr::topics::stabilityAck(), [this](const msg::StabilityAck& a) {
      acks.push_back(a);
      manager.command(a.alert_id, a.instance, nodes::PredictorApp::to_core(a.command), t);
      publish_changed();
    });
  }
  void publish_changed() {
    for (int i : manager.take_changed()) {
      endpoint.publish(tr::topics::stabilityWarning(),
                       nodes::PredictorApp::to_warning(
                           manager.alerts()[static_cast<std::size_t>(i)], msg::fromSeconds(t)));
    }
  }
  predictor::AlertManager manager;
  tr::InProcessTransport endpoint;
  std::vector<msg::StabilityAck> acks;
  double t = 0;
};

}  // namespace holdwatch::bridge::test
