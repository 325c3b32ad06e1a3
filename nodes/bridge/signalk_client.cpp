#include "nodes/bridge/signalk_client.hpp"

#include <cctype>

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

HoldValues from_cargo_state(const nodes::msg::CargoState& s, double predicted_heel_rad) {
  HoldValues h;
  h.hold = s.hold_index;
  h.liquefied_fraction = s.liquefied_fraction;
  h.heeling_moment_nm = s.cargo_moment_nm;
  h.predicted_heel_rad = predicted_heel_rad;
  return h;
}

std::string hold_path(int hold) { return "environment.cargo." + hold_segment(hold); }

std::string notification_path(const Alert& a) {
  return "notifications.cargo." + hold_segment(a.instance) + "." + camel(a.id);
}

const char* notification_state(const Alert& a) {
  if (a.state == AlertState::kNormal) return "normal";
  switch (a.priority) {
    case AlertPriority::kCaution: return "alert";
    case AlertPriority::kWarning: return "warn";
    case AlertPriority::kAlarm: return "alarm";
  }
  return "alert";
}

json notification_value(const Alert& a) {
  json method = json::array();
  if (a.state != AlertState::kNormal) method.push_back("visual");
  if (a.state == AlertState::kActiveUnacknowledged && a.priority != AlertPriority::kCaution) method.push_back("sound");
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

json values_delta(const std::vector<HoldValues>& holds, const std::string& source_label) {
  json values = json::array();
  for (const HoldValues& h : holds) {
    const std::string p = hold_path(h.hold);
    values.push_back({{"path", p + ".liquefiedFraction"}, {"value", h.liquefied_fraction}});
    values.push_back({{"path", p + ".heelingMoment"}, {"value", h.heeling_moment_nm}});
    values.push_back({{"path", p + ".predictedHeel"}, {"value", h.predicted_heel_rad}});
  }
  return {{"context", "vessels.self"},
          {"updates", json::array({{{"source", {{"label", source_label}}}, {"values", values}}})}};
}

json meta_delta(const std::vector<HoldValues>& holds) {
  json meta = json::array();
  for (const HoldValues& h : holds) {
    const std::string p = hold_path(h.hold);
    meta.push_back({{"path", p + ".liquefiedFraction"},
                    {"value", {{"units", "ratio"}, {"description", "liquefied fraction of the cargo mass"}}}});
    meta.push_back({{"path", p + ".heelingMoment"},
                    {"value", {{"units", "Nm"}, {"description", "cargo heeling moment about the ship's x axis"}}}});
    meta.push_back({{"path", p + ".predictedHeel"},
                    {"value", {{"units", "rad"}, {"description", "forecast heel angle, median"}}}});
  }
  return {{"context", "vessels.self"}, {"updates", json::array({{{"meta", meta}}})}};
}

json alert_delta(const Alert& a, bool reannounce, const std::string& source_label) {
  json values = json::array();
  const std::string p = notification_path(a);
  if (reannounce) {
    values.push_back({{"path", p}, {"value", {{"state", "normal"}, {"method", json::array()}, {"message", ""}}}});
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
  if (msg.is_discarded() || !msg.is_object() || !msg.contains("updates") || !msg["updates"].is_array()) return out;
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
      // json::value() throws on a field of another type: a server's odd status is not ours to crash on.
      const bool acknowledged = st.contains("acknowledged") && st["acknowledged"].is_boolean() &&
                                st["acknowledged"].get<bool>();
      const std::string at = st.contains("acknowledgedAt") && st["acknowledgedAt"].is_string()
                                 ? st["acknowledgedAt"].get<std::string>()
                                 : std::string();
      const bool silenced = st.contains("silenced") && st["silenced"].is_boolean() && st["silenced"].get<bool>();
      const Alert* a = nullptr;
      for (const Alert& candidate : alerts_) {
        if (candidate.id == it->second.first && candidate.instance == it->second.second) a = &candidate;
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

bool SignalKClient::connect(std::chrono::milliseconds timeout) {
  if (!ws_.connect(config_.host, config_.port, "/signalk/v1/stream?subscribe=none", timeout)) {
    error_ = ws_.error();
    return false;
  }
  // The server greets with a hello message first.
  if (!ws_.receive_text(timeout)) {
    error_ = "no hello from the Signal K server";
    return false;
  }
  const json sub = {{"context", "vessels.self"},
                    {"subscribe", json::array({{{"path", "notifications.cargo.*"}, {"policy", "instant"}}})}};
  return send(sub);
}

bool SignalKClient::send(const json& delta) {
  if (!ws_.send_text(delta.dump())) {
    error_ = "send to Signal K failed: " + ws_.error();
    return false;
  }
  return true;
}

bool SignalKClient::publish_holds(const std::vector<HoldValues>& holds) {
  if (!meta_sent_) {
    if (!send(meta_delta(holds))) return false;
    meta_sent_ = true;
  }
  return send(values_delta(holds, config_.source_label));
}

bool SignalKClient::publish_alerts() {
  const std::vector<Alert>& alerts = source_.alerts();
  for (std::size_t i = 0; i < alerts.size(); ++i) {
    const Alert& a = alerts[i];
    const int index = static_cast<int>(i);
    const auto it = published_.find(index);
    if (it != published_.end() && it->second.first == a.revision) continue;
    // The first publication of a never-raised alert says "normal" too, so displays know it.
    const bool resound = it != published_.end() && it->second.second == AlertState::kActiveSilenced &&
                         a.state == AlertState::kActiveUnacknowledged;
    const bool reraise = it != published_.end() && !active(it->second.second) &&
                         it->second.second != AlertState::kNormal && active(a.state);
    if (!send(alert_delta(a, resound || reraise, config_.source_label))) return false;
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
        if (a.id == c.id && a.instance == c.instance) c.result = source_.command(a.code, a.instance, c.command, t);
      }
      applied.push_back(std::move(c));
    }
  }
  return applied;
}

}  // namespace holdwatch::bridge::signalk
