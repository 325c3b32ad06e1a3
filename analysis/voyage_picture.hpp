// The picture of a voyage (`holdwatch voyage`, `holdwatch replay`, the sweep's runs): its CSV
// files in one layout, and analysis/voyage_picture.py (matplotlib) to draw them.
//
// Design note: the C++ writes what was published (states, forecasts, warnings) and the truth as
// plain CSV and the picture is drawn by one Python script, so that the three commands give one
// picture and it can be redrawn from the files alone. Files (t_s from `origin`):
//   nowcast.csv   t_s,hold,liquefied_fraction,mean_saturation,cog_shift_y_m,cargo_moment_nm,
//                 model_health                             one row per /cargo/<k>/state
//   truth.csv     t_s,roll_rad,heel_rad,hold<k>_liquefied_fraction...   /truth/state (header
//                 only when there is none; then k: the monitored holds)
//   forecast.csv  start_s,t_s,hold,liquefied_p10,liquefied_p50,liquefied_p90,heel_p10_rad,
//                 heel_p50_rad,heel_p90_rad                one row per forecast time; the
//                 liquefied fraction of /cargo/forecast is the envelope of the monitored holds:
//                 hold 0, or the hold itself when only one is monitored
//   warnings.csv  t_s,priority,state,alert_id,instance,revision,escalation_count,
//                 time_to_breach_s,source_quantity,value,threshold,text,cause   every
//                 /stability/warning (priority and state by name)
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "nodes/messages.hpp"

namespace holdwatch::analysis {

/// What a picture is drawn from (references: the caller keeps the messages).
struct PictureInput {
  const std::vector<int>& monitored;                               ///< hold numbers
  const std::vector<std::vector<nodes::msg::CargoState>>& states;  ///< per monitored hold
  const std::vector<nodes::msg::CargoForecast>& forecasts;
  const std::vector<nodes::msg::StabilityWarning>& warnings;
  const std::vector<nodes::msg::Truth>& truth;  ///< empty: no truth
  nodes::msg::TimeNs origin = 0;                ///< t_s = 0 here
};

/// The four CSV files as {file name, text}; deterministic (a function of the messages alone).
std::vector<std::pair<std::string, std::string>> picture_csvs(const PictureInput& in);

/// warnings.csv alone (replay writes it whatever the picture).
std::string warnings_csv(const std::vector<nodes::msg::StabilityWarning>& warnings,
                         nodes::msg::TimeNs origin);

const char* alert_priority_name(int priority);  ///< "none", "caution", "warning", "alarm"
const char* alert_state_name(int state);        ///< "normal", "active-unacknowledged", ...

/// A number as the picture's CSV files (and replay.csv) write it: 9 significant digits, "nan",
/// "inf", "-inf".
std::string picture_csv_number(double v);

/// Draws DIR/png_name for each of `dirs` with one run of analysis/voyage_picture.py (Debian's
/// /usr/bin/python3 and matplotlib); `title` empty: each directory's name. Returns false, with
/// the script's messages in `*log`, when it cannot run or refuses the files.
bool draw_pictures(const std::vector<std::string>& dirs, const std::string& png_name,
                   const std::string& title, std::string* log);

}  // namespace holdwatch::analysis
