// Signal K feed of the predictor: per-hold cargo values and every alert as a Signal K
// notification, over the server's WebSocket delta stream, plus the way back: an
// acknowledgement or silence given on a bridge display through the server's notifications API
// (POST /signalk/v2/api/notifications/<id>/acknowledge | /silence) reaches the alert source's
// command() (the AlertManager, or the bridge node's mirror that forwards it as /stability/ack).
//
// Paths (vessels.self):
//   environment.cargo.hold<k>.liquefiedFraction   [ratio 0..1]  liquefied fraction of the cargo mass
//   environment.cargo.hold<k>.heelingMoment       [N m]         cargo heeling moment about x
//   environment.cargo.hold<k>.predictedHeel       [rad]         forecast heel angle (median)
//   notifications.cargo.hold<k>.<alertId>          alert of rule id "<alert_id>" (snake_case id
//                                                  written camelCase), instance k;
//                                                  instance 0 (the ship) uses "ship" for hold<k>
// k is the hold number, 1-based (CargoState::hold_index), as the alerts' instance.
// Units are announced once per path with a meta delta (ratio, Nm, rad).
//
// Notification value: {"state", "method", "message", "bamState", "alertId", "alertInstance",
// "revision"[, "acknowledgeStatus": "Yes"]}:
//   BAM priority caution / warning / alarm -> state "alert" / "warn" / "alarm"; normal -> "normal"
//   method: ["visual","sound"] for an active-unacknowledged warning or alarm, ["visual"] for a
//   caution, a silenced, acknowledged or rectified alert, [] when normal.
//   acknowledgeStatus "Yes" tells the server that holdwatch's alert is acknowledged (for an
//   acknowledgement that came from the IEC 61162 side).
// The server keeps its own acknowledged/silenced status per notification until the state goes
// through "normal". When a silenced alarm sounds again (BAM: after 30 s) holdwatch therefore
// sends "normal" and the alarm again in one delta, so the server forgets the old silence.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "nodes/bridge/alert_source.hpp"
#include "nodes/bridge/websocket_client.hpp"
#include "nodes/messages.hpp"
#include "sim_core/predictor/alert_manager.hpp"

namespace holdwatch::bridge::signalk {

struct HoldValues {
  int hold = 1;                   ///< hold number k, 1-based
  double liquefied_fraction = 0;  ///< [-]
  double heeling_moment_nm = 0;   ///< [N m]
  double predicted_heel_rad = 0;  ///< [rad]
};

HoldValues from_cargo_state(const nodes::msg::CargoState& s, double predicted_heel_rad);

std::string hold_path(int hold);  ///< "environment.cargo.hold<k>"
std::string notification_path(const predictor::Alert& a);
const char* notification_state(const predictor::Alert& a);
nlohmann::json notification_value(const predictor::Alert& a);

nlohmann::json values_delta(const std::vector<HoldValues>& holds, const std::string& source_label);
nlohmann::json meta_delta(const std::vector<HoldValues>& holds);
/// `reannounce`: send "normal" first so the server drops an old acknowledged/silenced status.
nlohmann::json alert_delta(const predictor::Alert& a, bool reannounce, const std::string& source_label);

/// A command holdwatch derived from the server's notification status.
struct DisplayCommand {
  std::string path;
  std::string id;  ///< the alert's rule id
  int instance = 0;
  predictor::AckCommand command = predictor::AckCommand::kAcknowledge;
  predictor::CommandResult result;
};

/// Reads notification updates and turns a new acknowledgement (a new status.acknowledgedAt) or
/// a new silence (status.silenced false -> true) of one of holdwatch's alerts into a command.
/// Middleware-free: feed it the text of each stream message.
class StatusTracker {
 public:
  /// Registers the notification paths of the manager's alerts.
  explicit StatusTracker(const predictor::AlertManager& manager) : StatusTracker(manager.alerts()) {}
  /// The same for any list of alerts that lives as long as the tracker (an AlertSource's).
  explicit StatusTracker(const std::vector<predictor::Alert>& alerts) : alerts_(alerts) {}
  /// Commands implied by one delta message (not yet applied).
  std::vector<DisplayCommand> on_message(const std::string& text);

 private:
  struct Seen {
    std::string acknowledged_at;
    bool silenced = false;
  };
  const std::vector<predictor::Alert>& alerts_;
  std::map<std::string, std::pair<std::string, int>> by_path_;  ///< path -> (id, instance)
  std::map<std::string, Seen> seen_;
};

struct ClientConfig {
  std::string host = "127.0.0.1";  ///< server address (tests: 127.0.0.1 inside their namespace)
  int port = 3000;                 ///< HTTP/WebSocket port
  std::string source_label = "holdwatch";
};

/// The live connection. Not thread-safe; call from the node's loop.
class SignalKClient {
 public:
  SignalKClient(predictor::AlertManager& manager, ClientConfig config);
  SignalKClient(AlertSource& source, ClientConfig config);

  /// Opens the delta stream (subscribe=none) and subscribes to notifications.cargo.*; false
  /// with error() on failure.
  bool connect(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
  bool publish_holds(const std::vector<HoldValues>& holds);
  /// Publishes every alert whose revision changed since it was last published (all at the
  /// first call). Independent of take_changed(), which the NMEA publisher owns.
  bool publish_alerts();
  /// Reads the stream for up to `timeout`, applies acknowledgements/silences from the displays
  /// to the alert source at time t and returns them. Stops reading at the first quiet `timeout`.
  std::vector<DisplayCommand> poll(double t, std::chrono::milliseconds timeout);

  const std::string& error() const { return error_; }

 private:
  bool send(const nlohmann::json& delta);

  std::unique_ptr<AlertSource> owned_;  ///< the adapter when built on an AlertManager
  AlertSource& source_;
  ClientConfig config_;
  WebSocketClient ws_;
  StatusTracker tracker_;
  std::map<int, std::pair<int, predictor::AlertState>> published_;  ///< index -> (revision, state)
  bool meta_sent_ = false;
  std::string error_;
};

}  // namespace holdwatch::bridge::signalk
