// Signal K delta stream messages as the client reads them: StatusTracker::on_message() on any
// text, with holdwatch's alerts registered in every state a display command depends on.
#include <cstddef>
#include <cstdint>
#include <string>

#include "nodes/bridge/signalk_client.hpp"

namespace {

namespace pr = holdwatch::predictor;

pr::AlertManager& manager() {
  static pr::AlertManager m = [] {
    pr::AlertManager a;
    pr::AlertRule r;
    r.id = "cargo_liquefaction";
    r.code = 10001;
    r.title = "CARGO LIQUEFACTION";
    r.quantity = "liquefied fraction";
    r.priority = pr::AlertPriority::kAlarm;
    r.threshold = 0.3;
    r.clear_threshold = 0.2;
    r.min_on_time = 0;
    for (int instance = 0; instance < 3; ++instance) {
      r.instance = instance;
      const int index = a.add_rule(r);
      if (instance > 0) a.update(index, 1.0, 0.5, 0, "test");  // active
    }
    a.command("cargo_liquefaction", 2, pr::AckCommand::kSilence, 2.0);
    return a;
  }();
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 65536) return 0;
  holdwatch::bridge::signalk::StatusTracker tracker(manager());
  const std::string text(reinterpret_cast<const char*>(data), size);
  tracker.on_message(text);
  tracker.on_message(text);  // the same status again gives no new command
  return 0;
}
