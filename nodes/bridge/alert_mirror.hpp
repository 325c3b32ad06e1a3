// The bridge node's copy of the predictor's alerts, built from /stability/warning, as the
// AlertSource of the NMEA and Signal K outputs when the bridge runs apart from the predictor.
//
// The predictor's AlertManager stays the one owner of alert state and timers (escalation,
// silence). A command from the bridge is checked against the copy with the manager's own rules
// (predictor::check_command) and, when accepted, forwarded as /stability/ack; the copy changes
// when the predictor's next warning says so, and that warning leaves as the new ALF. A refusal
// is answered at once (the publisher's ARC). When the copy is behind (a warning still in flight),
// the predictor may refuse a command the copy accepted: it counts it in its diagnostics
// (acks_refused) and the alert stays as it was.
//
// Changes: a warning marks its alert changed when its state, priority, revision, escalation
// count or title differ from the copy, or when a request for repeat of it was forwarded (the
// predictor answers one with the same revision). The predictor's cyclic repeats of unchanged
// active alerts do not, even though their description follows the latest value: the cyclic ALC
// carries the list, and the next ALF the latest description.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "nodes/bridge/alert_source.hpp"
#include "nodes/messages.hpp"

namespace holdwatch::bridge {

class AlertMirror : public AlertSource {
 public:
  using AckSink = std::function<void(const nodes::msg::StabilityAck&)>;
  /// `sink` publishes the forwarded commands (the bridge node: on /stability/ack).
  explicit AlertMirror(AckSink sink) : sink_(std::move(sink)) {}

  /// Folds in one warning. False, with the reason, for one that cannot be an alert (priority or
  /// state out of range, a negative alert id); the copy is left as it was.
  bool on_warning(const nodes::msg::StabilityWarning& w, std::string* why = nullptr);

  void tick(double) override {}  // the predictor owns the timers
  std::vector<int> take_changed() override;
  const std::vector<predictor::Alert>& alerts() const override { return alerts_; }
  /// Checks the command against the copy; forwards it (stamped t [s]) when accepted.
  predictor::CommandResult command(int code, int instance, predictor::AckCommand cmd,
                                   double t) override;

  std::uint64_t forwarded() const { return forwarded_; }

  /// The alert a warning describes (title = text, description = cause, id = source_quantity).
  static predictor::Alert to_alert(const nodes::msg::StabilityWarning& w);
  static nodes::msg::AckCommand to_msg(predictor::AckCommand c);

 private:
  AckSink sink_;
  std::vector<predictor::Alert> alerts_;
  std::vector<char> changed_;
  std::vector<char> repeat_pending_;
  std::uint64_t forwarded_ = 0;
};

}  // namespace holdwatch::bridge
