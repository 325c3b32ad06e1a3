// Signal K feed of the predictor: per-hold cargo values and every alert as a Signal K
// notification, over the server's WebSocket delta stream, plus the way back: an
// acknowledgement or silence given on a bridge display through the server's notifications API
// (POST /signalk/v2/api/notifications/<id>/acknowledge | /silence) reaches the alert source's
// command() (the AlertManager, or the bridge node's mirror that forwards it as /stability/ack).
//
// Paths (vessels.self), SI units, each announced once with a meta delta (units, description):
//   per hold k (1-based, CargoState::hold_index, as the alerts' instance), from /cargo/<k>/state
//   and the hold's threshold crossing in /cargo/forecast ("liquefied_fraction_hold_<k>"):
//   environment.cargo.hold<k>.liquefiedFraction    [ratio]  liquefied fraction of the cargo mass
//   environment.cargo.hold<k>.meanSaturation       [ratio]  mean saturation of the pore space
//   environment.cargo.hold<k>.heelingMoment        [Nm]     cargo heeling moment about x
//   environment.cargo.hold<k>.liquefiedFractionP10|P90  [ratio]  p10|p90 of the liquefied
//                                                   fraction over the nowcast's ensemble members
//                                                   (CargoState liquefied_fraction_p10|p90; with
//                                                   one member both = liquefiedFraction)
//   environment.cargo.hold<k>.heelingMomentP10|P90 [Nm]     p10|p90 of the cargo heeling moment
//                                                   over the nowcast's members
//   environment.cargo.hold<k>.liquefiedProbability [ratio]  share of the forecast members whose
//                                                   liquefied fraction reaches the forecast's
//                                                   threshold (predictor.forecast.
//                                                   liquefied_threshold, 0.5 by default) in the
//                                                   horizon
//   environment.cargo.hold<k>.timeToLiquefiedP10|P50|P90  [s]  time to that crossing over the
//                                                   crossing members, from the forecast's start;
//                                                   null when no member crosses
//   the ship, from /cargo/forecast (every forecast period; "at the start" is its first sample,
//   the nowcast it started from; "at the horizon" its last sample, horizon_s later):
//   environment.cargo.ship.listFromCargo           [rad]    static heel from the cargo shift at
//                                                   the start (toward the side the cargo went;
//                                                   pi: no equilibrium, capsize)
//   environment.cargo.ship.residualArea            [m rad]  residual GZ area at the start
//   environment.cargo.ship.predictedHeel|P10|P90   [rad]    heel median|p10|p90 at the horizon
//   environment.cargo.ship.predictedResidualArea|P10|P90  [m rad]  residual area at the horizon
//   environment.cargo.ship.predictedLiquefiedFraction|P10|P90  [ratio]  at the horizon, the
//                                                   largest over the monitored holds (the
//                                                   forecast carries that envelope, not each hold)
//   environment.cargo.ship.forecastHorizon         [s]      horizon of the forecast
//   the ship, from /hull/imu (nodes/bridge/list_estimate.hpp):
//   environment.cargo.ship.measuredList            [rad]    measured list: mean roll over the
//                                                   list window (60 s), + = starboard down
//                                                   (as Signal K's roll); only once the samples
//                                                   span the window. Not navigation.attitude:
//                                                   that is the ship's own attitude sensor's
//                                                   instantaneous attitude, which a 60 s mean
//                                                   must not compete with.
//   notifications.cargo.hold<k>.<alertId>          alert of rule id "<alert_id>" (snake_case id
//                                                  written camelCase), instance k;
//                                                  instance 0 (the ship) uses "ship" for hold<k>
// No per-hold predictedHeel any more: the heel is one ship value (environment.cargo.ship).
// The forecast band values are the percentiles at the end of the horizon (one time for every
// band, as the heel forecast the bridge published before; the liquefied fraction and the heel
// of a shifting cargo grow over the horizon, so that is also their worst).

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
//
// (Re)connecting (MSC.252 alert state consistency): connect() reads the server's notifications
// of holdwatch (notifications.cargo.*) first. Their acknowledged/silenced status counts as seen
// (an old acknowledgement or silence is never taken for a new command), every alert is published
// again with its current state (a status the server keeps that the alert no longer has, e.g. the
// silence of an alarm that sounded again meanwhile, is cleared by "normal" first), and the meta
// and values are sent again. clear_stale(), called once the alert source's list is complete,
// sends "normal" for every notification the server had of an alert the source does not list
// (one that cleared while the bridge was down). A restarted server has none: everything is put
// again. The caller reconnects when connected() turns false (the bridge node: every second).
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "nodes/bridge/alert_source.hpp"
#include "nodes/bridge/websocket_client.hpp"
#include "nodes/messages.hpp"
#include "sim_core/predictor/alert_manager.hpp"

namespace holdwatch::bridge::signalk {

/// A threshold crossing of the forecast: probability within the horizon [-] and time to the
/// crossing from the forecast's start [s] (+inf: no member crosses; published as null).
struct CrossingValues {
  double probability = 0;
  double time_p10_s = 0, time_p50_s = 0, time_p90_s = 0;
};

struct Band {
  double p10 = 0, p50 = 0, p90 = 0;
};

struct HoldValues {
  int hold = 1;                             ///< hold number k, 1-based
  double liquefied_fraction = 0;            ///< [-]
  double heeling_moment_nm = 0;             ///< [N m]
  double mean_saturation = 0;               ///< [-]
  Band liquefied_fraction_range;            ///< [-] over the nowcast's ensemble members
  Band heeling_moment_nm_range;             ///< [N m] over the nowcast's ensemble members
  std::optional<CrossingValues> liquefied;  ///< the hold's crossing; none before a forecast has it
};

/// The ship's values of one forecast (see the paths above).
struct ShipForecastValues {
  double horizon_s = 0;             ///< [s]
  double list_from_cargo_rad = 0;   ///< [rad] at the start
  double residual_area_mrad = 0;    ///< [m rad] at the start
  Band heel_rad;                    ///< [rad] at the horizon
  Band residual_area_mrad_horizon;  ///< [m rad] at the horizon
  Band liquefied_fraction;          ///< [-] at the horizon, worst hold
};

struct ShipValues {
  std::optional<ShipForecastValues> forecast;  ///< none before the first forecast
  std::optional<double> measured_list_rad;     ///< [rad] none until the list window is covered
};

/// `forecast`: the latest /cargo/forecast (null: none yet).
HoldValues from_cargo_state(const nodes::msg::CargoState& s,
                            const nodes::msg::CargoForecast* forecast);
/// None when the forecast has no sample or a non-finite start/horizon value.
std::optional<ShipForecastValues> from_forecast(const nodes::msg::CargoForecast& f);
/// The crossing called `name` ("liquefied_fraction_hold_<k>"), if the forecast has it.
std::optional<CrossingValues> crossing(const nodes::msg::CargoForecast& f, const std::string& name);

std::string hold_path(int hold);  ///< "environment.cargo.hold<k>"; hold 0: "environment.cargo.ship"
std::string notification_path(const predictor::Alert& a);
const char* notification_state(const predictor::Alert& a);
nlohmann::json notification_value(const predictor::Alert& a);

/// Every value of the holds and the ship that is known (a ship value not yet known is left out).
nlohmann::json values_delta(const std::vector<HoldValues>& holds, const ShipValues& ship,
                            const std::string& source_label);
/// Units and descriptions of every path values_delta() can write for these holds.
nlohmann::json meta_delta(const std::vector<HoldValues>& holds);
/// `reannounce`: send "normal" first so the server drops an old acknowledged/silenced status.
nlohmann::json alert_delta(const predictor::Alert& a, bool reannounce,
                           const std::string& source_label);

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
  explicit StatusTracker(const predictor::AlertManager& manager)
      : StatusTracker(manager.alerts()) {}
  /// The same for any list of alerts that lives as long as the tracker (an AlertSource's).
  explicit StatusTracker(const std::vector<predictor::Alert>& alerts) : alerts_(alerts) {}
  /// Commands implied by one delta message (not yet applied).
  std::vector<DisplayCommand> on_message(const std::string& text);
  /// Forgets every status seen (a new connection).
  void forget() { seen_.clear(); }
  /// Takes a status the server already has as seen: it implies no command.
  void baseline(const std::string& path, const std::string& acknowledged_at, bool silenced) {
    seen_[path] = {acknowledged_at, silenced};
  }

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
  /// Signal K with security on: the file that keeps holdwatch's access token (written 0600).
  /// Without a token there, connect() makes a device access request (clientId and request kept
  /// in `<token_file>.request`) and keeps polling it until the server's administrator approves
  /// it. Empty: no token (a server with its security off).
  std::string token_file;
};

/// The live connection. Not thread-safe; call from the node's loop.
class SignalKClient {
 public:
  SignalKClient(predictor::AlertManager& manager, ClientConfig config);
  SignalKClient(AlertSource& source, ClientConfig config);

  /// Opens the delta stream (subscribe=none), subscribes to notifications.cargo.* and reads the
  /// server's notifications of holdwatch (see (Re)connecting above); false with error() on
  /// failure. Every alert, the meta and the values are published again after it.
  bool connect(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
  /// False once the connection was lost (a failed send, the server closed it).
  bool connected() const { return ws_.connected(); }
  /// "normal" for every notification the server had at connect() of an alert the source does
  /// not list; call when the source's list is complete. True when nothing is left to clear.
  bool clear_stale();
  /// A device access request is waiting for the server's administrator (connect() fails until
  /// it is approved; keep calling it).
  bool awaiting_access() const { return !request_href_.empty() && token_.empty(); }
  /// Successful connect() calls.
  std::uint64_t connects() const { return connects_; }
  /// Notifications cleared by clear_stale() since the start.
  std::uint64_t stale_cleared() const { return stale_cleared_; }
  /// The cargo values (the meta delta first, once per set of holds).
  bool publish_values(const std::vector<HoldValues>& holds, const ShipValues& ship = {});
  /// Publishes every alert whose revision changed since it was last published (all at the
  /// first call). Independent of take_changed(), which the NMEA publisher owns.
  bool publish_alerts();
  /// Reads the stream for up to `timeout`, applies acknowledgements/silences from the displays
  /// to the alert source at time t and returns them. Stops reading at the first quiet `timeout`.
  std::vector<DisplayCommand> poll(double t, std::chrono::milliseconds timeout);

  const std::string& error() const { return error_; }

 private:
  bool send(const nlohmann::json& delta);
  /// The token from token_file, or the access request's progress; false with error() while
  /// there is none yet.
  bool obtain_token(std::chrono::milliseconds timeout);
  /// The server refused the token (revoked, expired): forgotten, a new request follows.
  void forget_token(const std::string& why);

  std::string token_;
  std::string client_id_;     ///< of the device access request
  std::string request_href_;  ///< the pending request's status URL
  bool access_denied_ = false;

  std::unique_ptr<AlertSource> owned_;  ///< the adapter when built on an AlertManager
  AlertSource& source_;
  ClientConfig config_;
  WebSocketClient ws_;
  StatusTracker tracker_;
  std::map<int, std::pair<int, predictor::AlertState>> published_;  ///< index -> (revision, state)
  std::vector<int> meta_sent_for_;  ///< the holds the meta delta was sent for
  /// A notification of holdwatch the server had at connect().
  struct ServerNote {
    std::string state;  ///< Signal K state ("alarm", "normal", ...)
    bool silenced = false, acknowledged = false;
    nlohmann::json alert_id, instance;  ///< the value's alertId, alertInstance
  };
  std::map<std::string, ServerNote> server_notes_;  ///< path -> note; cleared or re-published
  std::uint64_t connects_ = 0, stale_cleared_ = 0;
  std::string error_;
};

}  // namespace holdwatch::bridge::signalk
