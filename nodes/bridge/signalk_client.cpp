#include "nodes/bridge/signalk_client.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>

#include "nodes/bridge/http_client.hpp"

namespace holdwatch::bridge::signalk {

using nlohmann::json;
using predictor::AckCommand;
using predictor::Alert;
using predictor::AlertPriority;
using predictor::AlertState;

namespace {
std::string camel(const std::string& snake) {
  std::string out;
  bool up = false;
  for (char c : snake) {
    if (c == '_' || c == '-' || c == ' ' || c == '.') {
      up = !out.empty();
      continue;
    }
    out += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    up = false;
  }
  return out;
}

std::string hold_segment(int instance) {
  return instance > 0 ? "hold" + std::to_string(instance) : "ship";
}

bool active(AlertState s) {
  return s == AlertState::kActiveUnacknowledged || s == AlertState::kActiveAcknowledged ||
         s == AlertState::kActiveSilenced;
}
}  // namespace

std::optional<CrossingValues> crossing(const nodes::msg::CargoForecast& f,
                                       const std::string& name) {
  for (const nodes::msg::ThresholdForecast& c : f.thresholds) {
    if (c.name != name) continue;
    if (!std::isfinite(c.probability)) return std::nullopt;
    return CrossingValues{c.probability, c.time_to_crossing_s_p10, c.time_to_crossing_s_p50,
                          c.time_to_crossing_s_p90};
  }
  return std::nullopt;
}

HoldValues from_cargo_state(const nodes::msg::CargoState& s,
                            const nodes::msg::CargoForecast* forecast) {
  HoldValues h;
  h.hold = s.hold_index;
  h.liquefied_fraction = s.liquefied_fraction;
  h.heeling_moment_nm = s.cargo_moment_nm;
  h.mean_saturation = s.mean_saturation;
  h.liquefied_fraction_range = {s.liquefied_fraction_p10, s.liquefied_fraction_p50,
                                s.liquefied_fraction_p90};
  h.heeling_moment_nm_range = {s.cargo_moment_nm_p10, s.cargo_moment_nm_p50, s.cargo_moment_nm_p90};
  if (forecast)
    h.liquefied = crossing(*forecast, "liquefied_fraction_hold_" + std::to_string(s.hold_index));
  return h;
}

std::optional<ShipForecastValues> from_forecast(const nodes::msg::CargoForecast& f) {
  const std::size_t n = f.times_s.size();
  const auto sized = [n](const std::vector<double>& v) { return v.size() == n; };
  if (n == 0 || !sized(f.heel_angle_rad_p10) || !sized(f.heel_angle_rad_p50) ||
      !sized(f.heel_angle_rad_p90) || !sized(f.residual_gz_area_mrad_p10) ||
      !sized(f.residual_gz_area_mrad_p50) || !sized(f.residual_gz_area_mrad_p90) ||
      !sized(f.liquefied_fraction_p10) || !sized(f.liquefied_fraction_p50) ||
      !sized(f.liquefied_fraction_p90)) {
    return std::nullopt;
  }
  const auto band = [](const std::vector<double>& p10, const std::vector<double>& p50,
                       const std::vector<double>& p90) {
    return Band{p10.back(), p50.back(), p90.back()};
  };
  ShipForecastValues v;
  v.horizon_s = f.horizon_s;
  // At the start every member is the nowcast: its median is the nowcast's value.
  v.list_from_cargo_rad = f.heel_angle_rad_p50.front();
  v.residual_area_mrad = f.residual_gz_area_mrad_p50.front();
  v.heel_rad = band(f.heel_angle_rad_p10, f.heel_angle_rad_p50, f.heel_angle_rad_p90);
  v.residual_area_mrad_horizon =
      band(f.residual_gz_area_mrad_p10, f.residual_gz_area_mrad_p50, f.residual_gz_area_mrad_p90);
  v.liquefied_fraction =
      band(f.liquefied_fraction_p10, f.liquefied_fraction_p50, f.liquefied_fraction_p90);
  for (double x : {v.horizon_s, v.list_from_cargo_rad, v.residual_area_mrad, v.heel_rad.p10,
                   v.heel_rad.p50, v.heel_rad.p90, v.residual_area_mrad_horizon.p10,
                   v.residual_area_mrad_horizon.p50, v.residual_area_mrad_horizon.p90,
                   v.liquefied_fraction.p10, v.liquefied_fraction.p50, v.liquefied_fraction.p90}) {
    if (!std::isfinite(x)) return std::nullopt;
  }
  return v;
}

std::string hold_path(int hold) {
  return "environment.cargo." + hold_segment(hold);
}

std::string notification_path(const Alert& a) {
  return "notifications.cargo." + hold_segment(a.instance) + "." + camel(a.id);
}

const char* notification_state(const Alert& a) {
  if (a.state == AlertState::kNormal) return "normal";
  switch (a.priority) {
    case AlertPriority::kCaution:
      return "alert";
    case AlertPriority::kWarning:
      return "warn";
    case AlertPriority::kAlarm:
      return "alarm";
  }
  return "alert";
}

json notification_value(const Alert& a) {
  json method = json::array();
  if (a.state != AlertState::kNormal) method.push_back("visual");
  if (a.state == AlertState::kActiveUnacknowledged && a.priority != AlertPriority::kCaution)
    method.push_back("sound");
  std::string message = a.title;
  if (a.state == AlertState::kRectifiedUnacknowledged) message += " (rectified, acknowledge)";
  if (!a.text.empty()) message += ": " + a.text;
  json v = {{"state", notification_state(a)},
            {"method", method},
            {"message", message},
            {"bamState", predictor::to_string(a.state)},
            {"alertId", a.code},
            {"alertInstance", a.instance},
            {"revision", a.revision}};
  if (a.state == AlertState::kActiveAcknowledged) v["acknowledgeStatus"] = "Yes";
  return v;
}

namespace {
// A time to a crossing: null when there is none (+inf; JSON has no infinity).
json seconds_or_null(double t) {
  return std::isfinite(t) ? json(t) : json(nullptr);
}

json meta_value(const char* units, const char* description) {
  return {{"units", units}, {"description", description}};
}
}  // namespace

json values_delta(const std::vector<HoldValues>& holds, const ShipValues& ship,
                  const std::string& source_label) {
  json values = json::array();
  const auto add = [&values](const std::string& path, json v) {
    values.push_back({{"path", path}, {"value", std::move(v)}});
  };
  for (const HoldValues& h : holds) {
    const std::string p = hold_path(h.hold);
    add(p + ".liquefiedFraction", h.liquefied_fraction);
    add(p + ".meanSaturation", h.mean_saturation);
    add(p + ".heelingMoment", h.heeling_moment_nm);
    add(p + ".liquefiedFractionP10", h.liquefied_fraction_range.p10);
    add(p + ".liquefiedFractionP90", h.liquefied_fraction_range.p90);
    add(p + ".heelingMomentP10", h.heeling_moment_nm_range.p10);
    add(p + ".heelingMomentP90", h.heeling_moment_nm_range.p90);
    if (h.liquefied) {
      add(p + ".liquefiedProbability", h.liquefied->probability);
      add(p + ".timeToLiquefiedP10", seconds_or_null(h.liquefied->time_p10_s));
      add(p + ".timeToLiquefiedP50", seconds_or_null(h.liquefied->time_p50_s));
      add(p + ".timeToLiquefiedP90", seconds_or_null(h.liquefied->time_p90_s));
    }
  }
  if (ship.forecast) {
    const ShipForecastValues& f = *ship.forecast;
    const std::string p = hold_path(0);
    add(p + ".listFromCargo", f.list_from_cargo_rad);
    add(p + ".residualArea", f.residual_area_mrad);
    add(p + ".predictedHeel", f.heel_rad.p50);
    add(p + ".predictedHeelP10", f.heel_rad.p10);
    add(p + ".predictedHeelP90", f.heel_rad.p90);
    add(p + ".predictedResidualArea", f.residual_area_mrad_horizon.p50);
    add(p + ".predictedResidualAreaP10", f.residual_area_mrad_horizon.p10);
    add(p + ".predictedResidualAreaP90", f.residual_area_mrad_horizon.p90);
    add(p + ".predictedLiquefiedFraction", f.liquefied_fraction.p50);
    add(p + ".predictedLiquefiedFractionP10", f.liquefied_fraction.p10);
    add(p + ".predictedLiquefiedFractionP90", f.liquefied_fraction.p90);
    add(p + ".forecastHorizon", f.horizon_s);
  }
  if (ship.measured_list_rad) add(hold_path(0) + ".measuredList", *ship.measured_list_rad);
  return {{"context", "vessels.self"},
          {"updates", json::array({{{"source", {{"label", source_label}}}, {"values", values}}})}};
}

json meta_delta(const std::vector<HoldValues>& holds) {
  json meta = json::array();
  const auto add = [&meta](const std::string& path, json v) {
    meta.push_back({{"path", path}, {"value", std::move(v)}});
  };
  for (const HoldValues& h : holds) {
    const std::string p = hold_path(h.hold);
    add(p + ".liquefiedFraction", meta_value("ratio", "liquefied fraction of the cargo mass"));
    add(p + ".meanSaturation", meta_value("ratio", "mean saturation of the cargo's pore space"));
    add(p + ".heelingMoment", meta_value("Nm", "cargo heeling moment about the ship's x axis"));
    add(p + ".liquefiedFractionP10",
        meta_value("ratio", "liquefied fraction, p10 over the nowcast's ensemble members"));
    add(p + ".liquefiedFractionP90",
        meta_value("ratio", "liquefied fraction, p90 over the nowcast's ensemble members"));
    add(p + ".heelingMomentP10",
        meta_value("Nm", "cargo heeling moment, p10 over the nowcast's ensemble members"));
    add(p + ".heelingMomentP90",
        meta_value("Nm", "cargo heeling moment, p90 over the nowcast's ensemble members"));
    add(p + ".liquefiedProbability", meta_value("ratio",
                                                "probability that the liquefied fraction reaches "
                                                "the forecast threshold within the horizon"));
    add(p + ".timeToLiquefiedP10",
        meta_value("s",
                   "time to the liquefied threshold from the forecast's start, p10 (null: none)"));
    add(p + ".timeToLiquefiedP50",
        meta_value(
            "s", "time to the liquefied threshold from the forecast's start, median (null: none)"));
    add(p + ".timeToLiquefiedP90",
        meta_value("s",
                   "time to the liquefied threshold from the forecast's start, p90 (null: none)"));
  }
  const std::string p = hold_path(0);
  add(p + ".listFromCargo",
      meta_value("rad", "static heel from the cargo shift at the forecast's start"));
  add(p + ".residualArea", meta_value("m rad", "residual GZ area at the forecast's start"));
  add(p + ".predictedHeel",
      meta_value("rad", "forecast heel angle at the end of the horizon, median"));
  add(p + ".predictedHeelP10",
      meta_value("rad", "forecast heel angle at the end of the horizon, p10"));
  add(p + ".predictedHeelP90",
      meta_value("rad", "forecast heel angle at the end of the horizon, p90"));
  add(p + ".predictedResidualArea",
      meta_value("m rad", "forecast residual GZ area at the end of the horizon, median"));
  add(p + ".predictedResidualAreaP10",
      meta_value("m rad", "forecast residual GZ area at the end of the horizon, p10"));
  add(p + ".predictedResidualAreaP90",
      meta_value("m rad", "forecast residual GZ area at the end of the horizon, p90"));
  add(p + ".predictedLiquefiedFraction",
      meta_value(
          "ratio",
          "forecast liquefied fraction at the end of the horizon, median, largest over the holds"));
  add(p + ".predictedLiquefiedFractionP10",
      meta_value(
          "ratio",
          "forecast liquefied fraction at the end of the horizon, p10, largest over the holds"));
  add(p + ".predictedLiquefiedFractionP90",
      meta_value(
          "ratio",
          "forecast liquefied fraction at the end of the horizon, p90, largest over the holds"));
  add(p + ".forecastHorizon", meta_value("s", "horizon of the cargo forecast"));
  add(p + ".measuredList", meta_value("rad",
                                      "measured list: mean roll of the IMU over the list window "
                                      "(60 s by default), + = starboard down"));
  return {{"context", "vessels.self"}, {"updates", json::array({{{"meta", meta}}})}};
}

json alert_delta(const Alert& a, bool reannounce, const std::string& source_label) {
  json values = json::array();
  const std::string p = notification_path(a);
  if (reannounce) {
    values.push_back(
        {{"path", p},
         {"value", {{"state", "normal"}, {"method", json::array()}, {"message", ""}}}});
  }
  values.push_back({{"path", p}, {"value", notification_value(a)}});
  return {{"context", "vessels.self"},
          {"updates", json::array({{{"source", {{"label", source_label}}}, {"values", values}}})}};
}

std::vector<DisplayCommand> StatusTracker::on_message(const std::string& text) {
  std::vector<DisplayCommand> out;
  if (by_path_.size() != alerts_.size()) {
    by_path_.clear();
    for (const Alert& a : alerts_) by_path_[notification_path(a)] = {a.id, a.instance};
  }
  const json msg = json::parse(text, nullptr, false);
  if (msg.is_discarded() || !msg.is_object() || !msg.contains("updates") ||
      !msg["updates"].is_array())
    return out;
  for (const json& u : msg["updates"]) {
    if (!u.is_object() || !u.contains("values") || !u["values"].is_array()) continue;
    for (const json& v : u["values"]) {
      if (!v.is_object() || !v.contains("path") || !v["path"].is_string()) continue;
      const std::string path = v["path"].get<std::string>();
      const auto it = by_path_.find(path);
      if (it == by_path_.end() || !v.contains("value") || !v["value"].is_object()) continue;
      const json& value = v["value"];
      if (!value.contains("status") || !value["status"].is_object()) continue;
      const json& st = value["status"];
      Seen& seen = seen_[path];
      // json::value() throws on a field of another type: a server's odd status is not ours to crash
      // on.
      const bool acknowledged = st.contains("acknowledged") && st["acknowledged"].is_boolean() &&
                                st["acknowledged"].get<bool>();
      const std::string at = st.contains("acknowledgedAt") && st["acknowledgedAt"].is_string()
                                 ? st["acknowledgedAt"].get<std::string>()
                                 : std::string();
      const bool silenced =
          st.contains("silenced") && st["silenced"].is_boolean() && st["silenced"].get<bool>();
      const Alert* a = nullptr;
      for (const Alert& candidate : alerts_) {
        if (candidate.id == it->second.first && candidate.instance == it->second.second)
          a = &candidate;
      }
      const bool needs_ack = a && (a->state == AlertState::kActiveUnacknowledged ||
                                   a->state == AlertState::kActiveSilenced ||
                                   a->state == AlertState::kRectifiedUnacknowledged);
      if (acknowledged && !at.empty() && at != seen.acknowledged_at && needs_ack) {
        out.push_back({path, it->second.first, it->second.second, AckCommand::kAcknowledge, {}});
      } else if (silenced && !seen.silenced && a && a->state == AlertState::kActiveUnacknowledged) {
        out.push_back({path, it->second.first, it->second.second, AckCommand::kSilence, {}});
      }
      if (acknowledged) seen.acknowledged_at = at;
      seen.silenced = silenced;
    }
  }
  return out;
}

SignalKClient::SignalKClient(predictor::AlertManager& manager, ClientConfig config)
    : owned_(std::make_unique<ManagerAlertSource>(manager)),
      source_(*owned_),
      config_(std::move(config)),
      tracker_(source_.alerts()) {}

SignalKClient::SignalKClient(AlertSource& source, ClientConfig config)
    : source_(source), config_(std::move(config)), tracker_(source_.alerts()) {}

namespace {
std::string read_first_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

// Writes `text` to `path` readable by its owner only (a token is a password).
bool write_private(const std::string& path, const std::string& text, std::string* error) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0 || ::fchmod(fd, 0600) != 0 ||
      ::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size())) {
    *error = path + ": " + std::strerror(errno);
    if (fd >= 0) ::close(fd);
    return false;
  }
  ::close(fd);
  return true;
}

// A random (version 4) UUID: the clientId of holdwatch's device access request.
std::string random_uuid() {
  std::random_device rd;
  unsigned char b[16];
  for (auto& x : b) x = static_cast<unsigned char>(rd());
  b[6] = static_cast<unsigned char>((b[6] & 0x0F) | 0x40);
  b[8] = static_cast<unsigned char>((b[8] & 0x3F) | 0x80);
  char out[37];
  std::snprintf(out, sizeof out,
                "%02x%02x%02x%02x-%02x%02x-%02x%02x-%02x%02x-%02x%02x%02x%02x%02x%02x", b[0], b[1],
                b[2], b[3], b[4], b[5], b[6], b[7], b[8], b[9], b[10], b[11], b[12], b[13], b[14],
                b[15]);
  return out;
}
}  // namespace

bool SignalKClient::obtain_token(std::chrono::milliseconds timeout) {
  if (!token_.empty()) return true;
  token_ = read_first_line(config_.token_file);
  if (!token_.empty()) return true;
  const std::string request_file = config_.token_file + ".request";
  const auto denied = [&] {
    error_ = "the Signal K server's administrator denied holdwatch's access request (clientId " +
             client_id_ + "); remove " + request_file + " and restart to ask again";
    return false;
  };
  if (access_denied_) return denied();
  if (client_id_.empty()) {
    const json kept = json::parse(read_first_line(request_file), nullptr, false);
    if (kept.is_object() && kept.value("clientId", json()).is_string()) {
      client_id_ = kept["clientId"];
      if (kept.value("href", json()).is_string()) request_href_ = kept["href"];
    } else {
      client_id_ = random_uuid();
    }
  }
  if (request_href_.empty()) {
    const json body = {{"clientId", client_id_},
                       {"description", config_.source_label + ": cargo liquefaction alerts"},
                       {"permissions", "readwrite"}};
    const HttpResponse r =
        http_request(config_.host, config_.port, "POST", "/signalk/v1/access/requests", body.dump(),
                     "application/json", timeout);
    const json answer = json::parse(r.body, nullptr, false);
    if ((r.status != 202 && r.status != 200) || !answer.is_object() ||
        !answer.value("href", json()).is_string()) {
      error_ =
          "Signal K device access request refused: " +
          (r.status ? "HTTP " + std::to_string(r.status) + " " + r.body.substr(0, 200) : r.error);
      return false;
    }
    request_href_ = answer["href"];
    if (!write_private(request_file,
                       json{{"clientId", client_id_}, {"href", request_href_}}.dump() + "\n",
                       &error_)) {
      return false;
    }
  }
  const HttpResponse r = http_request(config_.host, config_.port, "GET", request_href_, {},
                                      "application/json", timeout);
  const json status = json::parse(r.body, nullptr, false);
  if (r.status == 404) {  // the server forgot it (restarted): ask again
    request_href_.clear();
    std::remove(request_file.c_str());
    error_ = "the Signal K server forgot holdwatch's access request; asking again";
    return false;
  }
  if (!status.is_object()) {
    error_ = "Signal K access request status: " +
             (r.status ? "HTTP " + std::to_string(r.status) : r.error);
    return false;
  }
  const json access = status.value("accessRequest", json::object());
  if (status.value("state", "") != "COMPLETED" || !access.is_object()) {
    error_ =
        "waiting for the Signal K server's administrator to approve holdwatch's access request "
        "(clientId " +
        client_id_ + ")";
    return false;
  }
  if (access.value("permission", "") != "APPROVED" || !access.value("token", json()).is_string()) {
    access_denied_ = true;
    request_href_.clear();
    return denied();
  }
  if (!write_private(config_.token_file, access["token"].get<std::string>() + "\n", &error_))
    return false;
  token_ = access["token"];
  std::remove(request_file.c_str());
  return true;
}

void SignalKClient::forget_token(const std::string& why) {
  token_.clear();
  std::remove(config_.token_file.c_str());
  error_ = why + "; a new access request follows";
}

bool SignalKClient::connect(std::chrono::milliseconds timeout) {
  if (!config_.token_file.empty() && !obtain_token(timeout)) return false;
  if (!ws_.connect(config_.host, config_.port, "/signalk/v1/stream?subscribe=none", timeout,
                   token_)) {
    if (!token_.empty() && ws_.error().find("HTTP 401") != std::string::npos) {
      forget_token("the Signal K server refused holdwatch's token (revoked or expired)");
      return false;
    }
    error_ = ws_.error();
    return false;
  }
  // The server greets with a hello message first.
  if (!ws_.receive_text(timeout)) {
    error_ = "no hello from the Signal K server";
    return false;
  }
  const json sub = {
      {"context", "vessels.self"},
      {"subscribe", json::array({{{"path", "notifications.cargo.*"}, {"policy", "instant"}}})}};
  if (!send(sub)) return false;
  // What the server holds of holdwatch's notifications (a restarted bridge's predecessor's, or
  // none from a restarted server). 404: none.
  const HttpResponse r = http_request(config_.host, config_.port, "GET",
                                      "/signalk/v1/api/vessels/self/notifications/cargo", {},
                                      "application/json", timeout, token_);
  if (r.status != 200 && r.status != 404) {
    error_ = "reading the server's notifications: " +
             (r.status ? "HTTP " + std::to_string(r.status) : r.error);
    ws_.close();
    return false;
  }
  server_notes_.clear();
  tracker_.forget();
  const json tree = r.status == 200 ? json::parse(r.body, nullptr, false) : json();
  const auto walk = [this](const auto& self, const json& node, const std::string& path) -> void {
    if (!node.is_object()) return;
    if (node.contains("value") && node["value"].is_object()) {
      const json& v = node["value"];
      if (!v.contains("alertId")) return;  // not one of holdwatch's
      ServerNote n;
      n.state = v.contains("state") && v["state"].is_string() ? v["state"].get<std::string>() : "";
      n.alert_id = v["alertId"];
      n.instance = v.contains("alertInstance") ? v["alertInstance"] : json();
      std::string at;
      if (v.contains("status") && v["status"].is_object()) {
        const json& st = v["status"];
        n.silenced =
            st.contains("silenced") && st["silenced"].is_boolean() && st["silenced"].get<bool>();
        n.acknowledged = st.contains("acknowledged") && st["acknowledged"].is_boolean() &&
                         st["acknowledged"].get<bool>();
        if (st.contains("acknowledgedAt") && st["acknowledgedAt"].is_string())
          at = st["acknowledgedAt"].get<std::string>();
      }
      tracker_.baseline(path, at, n.silenced);
      server_notes_[path] = std::move(n);
      return;
    }
    for (const auto& [k, child] : node.items()) {
      if (k != "meta" && k != "values" && k != "$source") self(self, child, path + "." + k);
    }
  };
  walk(walk, tree, "notifications.cargo");
  // Everything again on this connection.
  published_.clear();
  meta_sent_for_.clear();
  ++connects_;
  return true;
}

bool SignalKClient::clear_stale() {
  for (auto it = server_notes_.begin(); it != server_notes_.end();) {
    const ServerNote& n = it->second;
    bool listed = false;
    for (const Alert& a : source_.alerts()) listed = listed || notification_path(a) == it->first;
    if (listed || n.state == "normal") {
      it = server_notes_.erase(it);  // publish_alerts() puts the listed ones' current state
      continue;
    }
    const json value = {
        {"state", "normal"},     {"method", json::array()},
        {"message", ""},         {"bamState", predictor::to_string(AlertState::kNormal)},
        {"alertId", n.alert_id}, {"alertInstance", n.instance}};
    const json delta = {
        {"context", "vessels.self"},
        {"updates",
         json::array({{{"source", {{"label", config_.source_label}}},
                       {"values", json::array({{{"path", it->first}, {"value", value}}})}}})}};
    if (!send(delta)) return false;
    ++stale_cleared_;
    it = server_notes_.erase(it);
  }
  return true;
}

bool SignalKClient::send(const json& delta) {
  if (!ws_.send_text(delta.dump())) {
    error_ = "send to Signal K failed: " + ws_.error();
    return false;
  }
  return true;
}

bool SignalKClient::publish_values(const std::vector<HoldValues>& holds, const ShipValues& ship) {
  std::vector<int> ks;
  for (const HoldValues& h : holds) ks.push_back(h.hold);
  if (ks != meta_sent_for_) {
    if (!send(meta_delta(holds))) return false;
    meta_sent_for_ = ks;
  }
  return send(values_delta(holds, ship, config_.source_label));
}

bool SignalKClient::publish_alerts() {
  const std::vector<Alert>& alerts = source_.alerts();
  for (std::size_t i = 0; i < alerts.size(); ++i) {
    const Alert& a = alerts[i];
    const int index = static_cast<int>(i);
    const auto it = published_.find(index);
    if (it != published_.end() && it->second.first == a.revision) continue;
    // The first publication of a never-raised alert says "normal" too, so displays know it.
    const bool resound = it != published_.end() &&
                         it->second.second == AlertState::kActiveSilenced &&
                         a.state == AlertState::kActiveUnacknowledged;
    const bool reraise = it != published_.end() && !active(it->second.second) &&
                         it->second.second != AlertState::kNormal && active(a.state);
    // First on this connection: a status the server kept from before that the alert has not
    // (any more) is dropped by "normal" first.
    bool stale_status = false;
    if (it == published_.end() && a.state != AlertState::kNormal) {
      const auto note = server_notes_.find(notification_path(a));
      stale_status = note != server_notes_.end() &&
                     ((note->second.silenced && a.state != AlertState::kActiveSilenced) ||
                      (note->second.acknowledged && a.state != AlertState::kActiveAcknowledged));
    }
    if (!send(alert_delta(a, resound || reraise || stale_status, config_.source_label)))
      return false;
    published_[index] = {a.revision, a.state};
  }
  return true;
}

std::vector<DisplayCommand> SignalKClient::poll(double t, std::chrono::milliseconds timeout) {
  std::vector<DisplayCommand> applied;
  while (true) {
    const std::optional<std::string> msg = ws_.receive_text(timeout);
    if (!msg) break;
    for (DisplayCommand& c : tracker_.on_message(*msg)) {
      c.result = {false, "alert " + c.id + " instance " + std::to_string(c.instance) + " is gone"};
      for (const Alert& a : source_.alerts()) {
        if (a.id == c.id && a.instance == c.instance)
          c.result = source_.command(a.code, a.instance, c.command, t);
      }
      applied.push_back(std::move(c));
    }
  }
  return applied;
}

}  // namespace holdwatch::bridge::signalk
