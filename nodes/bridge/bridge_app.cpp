#include "nodes/bridge/bridge_app.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace holdwatch::bridge {

namespace msg = nodes::msg;
namespace tr = nodes::transport;

namespace {
double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string source_of(const BridgeAppConfig& c) {
  return c.source_id.empty() ? c.alerts.talker + "0001" : c.source_id;
}

std::string endpoint_text(const iec450::Endpoint& e) {
  return e.address + ":" + std::to_string(e.port);
}

// Own HRM samples are recognised by their stamps among the latest this many.
constexpr std::size_t kOwnStampMemory = 256;
}  // namespace

BridgeApp::BridgeApp(tr::Transport& transport, BridgeAppConfig config)
    : transport_(transport),
      config_(std::move(config)),
      mirror_([this](const msg::StabilityAck& a) {
        transport_.publish(tr::topics::stabilityAck(), a);
        ++stats_.acks_published;
      }),
      publisher_(mirror_, config_.alerts),
      framer_(source_of(config_)),
      hrm_(config_.hrm) {
  if (config_.destination.port <= 0 || config_.destination.port > 65535) {
    throw std::invalid_argument("bridge: the destination needs a UDP port 1-65535 (got " +
                                std::to_string(config_.destination.port) + ")");
  }
  if (!(config_.signalk_period_s > 0)) throw std::invalid_argument("bridge: signalk_period_s must be > 0");
  // Datagrams to 127.0.0.1 leave from loopback; to another address from any local one.
  out_ = std::make_unique<iec450::UdpSocket>(
      iec450::Endpoint{config_.destination.address == "127.0.0.1" ? "127.0.0.1" : "0.0.0.0", 0});
  if (config_.listen) in_ = std::make_unique<iec450::UdpSocket>(*config_.listen);
  transport_.advertise(tr::topics::stabilityAck());
  transport_.subscribe(tr::topics::stabilityWarning(), [this](const msg::StabilityWarning& w) { on_warning(w); });
  for (int k : config_.holds) {
    transport_.subscribe(tr::topics::cargoState(k), [this](const msg::CargoState& s) {
      states_[s.hold_index] = s;
      states_new_ = true;
    });
  }
  transport_.subscribe(tr::topics::cargoForecast(), [this](const msg::CargoForecast& f) {
    // The forecast carries one heel series for the ship: its median at the end of the horizon.
    if (!f.heel_angle_rad_p50.empty() && std::isfinite(f.heel_angle_rad_p50.back())) {
      predicted_heel_rad_ = f.heel_angle_rad_p50.back();
      states_new_ = true;
    }
  });
  if (config_.use_sim_time) {
    transport_.subscribe(tr::topics::clock(), [this](const msg::Clock& c) { clock_ns_ = std::max(clock_ns_, c.clock_ns); });
  }
  if (config_.signalk) {
    signalk_ = std::make_unique<signalk::SignalKClient>(mirror_, config_.signalk_config);
    if (!signalk_->connect()) {
      throw std::runtime_error("bridge: Signal K server " + config_.signalk_config.host + ":" +
                               std::to_string(config_.signalk_config.port) + ": " + signalk_->error());
    }
  }
  last_input_wall_ = wall_seconds();
}

int BridgeApp::listen_port() const { return in_ ? in_->port() : 0; }

void BridgeApp::problem(const std::string& what) { stats_.last_problem = what; }

void BridgeApp::on_warning(const msg::StabilityWarning& w) {
  last_input_wall_ = wall_seconds();
  ++stats_.warnings_received;
  std::string why;
  if (!mirror_.on_warning(w, &why)) {
    ++stats_.warnings_rejected;
    problem("rejected " + why);
  }
}

void BridgeApp::on_datagram(std::string_view d, double t) {
  ++stats_.datagrams_received;
  const std::string_view header(iec450::kHeader, iec450::kHeaderSize);
  if (d.size() >= header.size() && d.compare(0, header.size(), header) == 0) {
    const nmea::Parsed<std::vector<iec450::Line>> lines = iec450::decode_datagram(d);
    if (!lines) {
      ++stats_.datagrams_rejected;
      problem("rejected datagram: " + lines.error);
      return;
    }
    for (const iec450::Line& l : *lines.value) on_sentence(l.sentence, t);
    return;
  }
  // Bare IEC 61162-1 lines (a serial-to-UDP gateway): one sentence per line.
  std::size_t start = 0;
  bool any = false;
  while (start < d.size()) {
    std::size_t end = d.find('\n', start);
    if (end == std::string_view::npos) end = d.size();
    const std::string_view line = d.substr(start, end - start);
    if (!line.empty() && line != "\r") {
      on_sentence(line, t);
      any = true;
    }
    start = end + 1;
  }
  if (!any) {
    ++stats_.datagrams_rejected;
    problem("rejected datagram: empty");
  }
}

void BridgeApp::on_sentence(std::string_view line, double t) {
  const nmea::Parsed<nmea::Sentence> s = nmea::decode(line);
  if (!s) {
    ++stats_.sentences_ignored;
    problem("rejected sentence: " + s.error);
    return;
  }
  if (s.value->formatter == "HRM") {
    ++stats_.hrm_received;
    const nmea::Parsed<nmea::HrmSentence> h = nmea::decode_hrm(*s.value);
    if (!h) {
      ++stats_.hrm_rejected;
      problem("rejected HRM: " + h.error);
      return;
    }
    if (config_.hrm_roll) {
      start_hrm();
      hrm_.on_hrm(*h.value, t);
    }
    return;
  }
  if (s.value->formatter != "ACN") {
    ++stats_.sentences_ignored;
    return;
  }
  ++stats_.acn_received;
  const CommandOutcome o = publisher_.handle_sentence(line, t);
  if (!o.for_us) {
    // A malformed ACN (reason "rejected ...") or another source's alert.
    if (o.reason.rfind("rejected", 0) == 0) ++stats_.acn_rejected;
    problem("ACN " + o.reason);
    return;
  }
  if (o.accepted) {
    ++stats_.acn_accepted;
  } else {
    ++stats_.acn_refused;
    problem("ACN refused: " + o.reason);
  }
  for (const Message& m : o.reply) send(m, t);
}

void BridgeApp::start_hrm() {
  if (hrm_started_) return;
  hrm_started_ = true;
  tr::Topic<msg::Imu> imu = tr::topics::hullImu();
  imu.qos = config_.sensor_qos;
  transport_.advertise(imu);
  transport_.subscribe(imu, [this](const msg::Imu& m) {
    if (std::find(own_imu_stamps_.begin(), own_imu_stamps_.end(), m.header.stamp_ns) != own_imu_stamps_.end()) return;
    foreign_imu_ = true;
  });
}

void BridgeApp::send(const Message& m, double t) {
  if (m.empty()) return;
  const std::string datagram = framer_.frame(m, t);
  std::string error;
  if (!out_->send_to(config_.destination, datagram, &error)) {
    ++stats_.send_failures;
    problem("send to " + endpoint_text(config_.destination) + ": " + error);
    return;
  }
  ++stats_.datagrams_sent;
  stats_.sentences_sent += m.size();
  const std::string f = m.front().size() > 6 ? m.front().substr(3, 3) : "";
  if (f == "ALF") ++stats_.alf_sent;
  else if (f == "ALC") ++stats_.alc_sent;
  else if (f == "HBT") ++stats_.hbt_sent;
  else if (f == "ALR") ++stats_.alr_sent;
  else if (f == "ARC") ++stats_.arc_sent;
}

void BridgeApp::publish_signalk(double t) {
  if (!signalk_) return;
  for (const signalk::DisplayCommand& c : signalk_->poll(t, std::chrono::milliseconds(0))) {
    ++stats_.signalk_commands;
    if (!c.result.accepted) problem("Signal K " + c.path + ": " + c.result.reason);
  }
  bool ok = signalk_->publish_alerts();
  if (ok && states_new_ && t >= next_signalk_ && !states_.empty()) {
    std::vector<signalk::HoldValues> holds;
    for (const auto& [k, s] : states_) holds.push_back(signalk::from_cargo_state(s, predicted_heel_rad_));
    ok = signalk_->publish_holds(holds);
    states_new_ = false;
    next_signalk_ = t + config_.signalk_period_s;
    if (ok) ++stats_.signalk_updates;
  }
  if (!ok) {
    ++stats_.signalk_failures;
    problem(signalk_->error());
  }
}

void BridgeApp::work(double t) {
  if (in_) {
    // Bounded: a flood on the port cannot starve the outputs.
    for (int i = 0; i < 64; ++i) {
      const std::optional<std::string> d = in_->receive(std::chrono::milliseconds(0));
      if (!d) break;
      on_datagram(*d, t);
    }
  }
  if (foreign_imu_) {
    hrm_.on_foreign_imu(t);
    foreign_imu_ = false;
  }
  if (hrm_started_) {
    tr::Topic<msg::Imu> imu = tr::topics::hullImu();
    imu.qos = config_.sensor_qos;
    for (const msg::Imu& m : hrm_.samples_until(t)) {
      own_imu_stamps_.push_back(m.header.stamp_ns);
      if (own_imu_stamps_.size() > kOwnStampMemory) own_imu_stamps_.erase(own_imu_stamps_.begin());
      transport_.publish(imu, m);
      ++stats_.imu_from_hrm;
    }
  }
  publish_signalk(t);
  for (const Message& m : publisher_.poll(t)) send(m, t);
}

std::size_t BridgeApp::spinOnce(double t) {
  const std::size_t n = transport_.spinOnce();
  work(t);
  return n;
}

double BridgeApp::now() const {
  if (config_.use_sim_time) return clock_ns_ < 0 ? -1.0 : msg::toSeconds(clock_ns_);
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int BridgeApp::run(const std::atomic<bool>* stop, double duration_s, double idle_timeout_s) {
  double start = -1;
  while (!(stop && stop->load())) {
    transport_.spinFor(std::chrono::milliseconds(10));
    const double t = now();
    if (t < 0) continue;  // sim time: no /clock yet
    if (start < 0) start = t;
    work(t);
    if (duration_s > 0 && t - start >= duration_s) break;
    if (idle_timeout_s > 0 && wall_seconds() - last_input_wall_ > idle_timeout_s) return 2;
  }
  return 0;
}

std::function<void(double)> InProcessBridge::attach(const std::shared_ptr<tr::InProcessBus>& bus) {
  app_.reset();
  endpoint_ = std::make_unique<tr::InProcessTransport>(bus);
  app_ = std::make_unique<BridgeApp>(*endpoint_, config_);
  BridgeApp* app = app_.get();
  return [app](double t) { app->spinOnce(t); };
}

std::string summary(const BridgeAppStats& s) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%llu datagrams sent (%llu ALF, %llu ALC, %llu HBT, %llu ALR, %llu ARC; %llu failed), "
                "%llu warnings received (%llu rejected), ACN %llu: %llu accepted, %llu refused, %llu malformed; "
                "%llu acks published; HRM %llu (%llu rejected), %llu IMU samples from HRM; "
                "Signal K %llu updates, %llu commands, %llu failures",
                static_cast<unsigned long long>(s.datagrams_sent), static_cast<unsigned long long>(s.alf_sent),
                static_cast<unsigned long long>(s.alc_sent), static_cast<unsigned long long>(s.hbt_sent),
                static_cast<unsigned long long>(s.alr_sent), static_cast<unsigned long long>(s.arc_sent),
                static_cast<unsigned long long>(s.send_failures), static_cast<unsigned long long>(s.warnings_received),
                static_cast<unsigned long long>(s.warnings_rejected), static_cast<unsigned long long>(s.acn_received),
                static_cast<unsigned long long>(s.acn_accepted), static_cast<unsigned long long>(s.acn_refused),
                static_cast<unsigned long long>(s.acn_rejected), static_cast<unsigned long long>(s.acks_published),
                static_cast<unsigned long long>(s.hrm_received), static_cast<unsigned long long>(s.hrm_rejected),
                static_cast<unsigned long long>(s.imu_from_hrm), static_cast<unsigned long long>(s.signalk_updates),
                static_cast<unsigned long long>(s.signalk_commands), static_cast<unsigned long long>(s.signalk_failures));
  return buf;
}

}  // namespace holdwatch::bridge
