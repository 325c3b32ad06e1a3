#include "sim_core/predictor/sensor_check.hpp"

#include <cmath>
#include <stdexcept>

#include "sim_core/common/format.hpp"

namespace holdwatch::predictor {

SensorCheck::SensorCheck(const SensorCheckDef& def, std::size_t sensors)
    : def_(def), sensors_(sensors) {
  if (!(def_.window > 0) || !(def_.suspect_innovation > 0) || !(def_.suspect_after >= 0) ||
      !(def_.agree_after >= 0)) {
    throw std::invalid_argument(
        "sensor check: need window > 0, suspect_innovation > 0, suspect_after >= 0 and "
        "agree_after >= 0");
  }
}

double SensorCheck::difference(std::size_t s) const {
  double sum = 0;
  int others = 0;
  for (std::size_t k = 0; k < sensors_.size(); ++k) {
    if (k == s || !sensors_[k].have || sensors_[k].suspect) continue;
    sum += sensors_[k].mean;
    ++others;
  }
  return others > 0 ? sensors_[s].mean - sum / others : std::nan("");
}

bool SensorCheck::disagrees_most(std::size_t s) const {
  const double d = difference(s);
  if (!(std::abs(d) > def_.suspect_innovation)) return false;
  for (std::size_t k = 0; k < sensors_.size(); ++k) {
    if (k != s && sensors_[k].have && !sensors_[k].suspect &&
        std::abs(sensors_[k].mean) > std::abs(sensors_[s].mean)) {
      return false;
    }
  }
  return true;
}

void SensorCheck::add(std::size_t s, double t, double innovation) {
  if (!def_.enabled || s >= sensors_.size() || !std::isfinite(innovation) || !std::isfinite(t)) {
    return;
  }
  Sensor& x = sensors_[s];
  if (!x.have) {
    x.mean = innovation;
    x.have = true;
  } else {
    const double a = 1.0 - std::exp(-std::max(0.0, t - x.last_t) / def_.window);
    x.mean += a * (innovation - x.mean);
  }
  x.last_t = t;
  if (!x.suspect) {
    x.disagree_since = disagrees_most(s) ? (x.disagree_since < 0 ? t : x.disagree_since) : -1;
    if (x.disagree_since >= 0 && t - x.disagree_since >= def_.suspect_after) {
      x.suspect = true;
      ++x.flagged;
      x.agree_since = -1;
    }
  } else {
    const double d = difference(s);
    const bool agrees = std::isfinite(d) && std::abs(d) <= 0.5 * def_.suspect_innovation;
    x.agree_since = agrees ? (x.agree_since < 0 ? t : x.agree_since) : -1;
    if (x.agree_since >= 0 && t - x.agree_since >= def_.agree_after) {
      x.suspect = false;
      x.disagree_since = -1;
    }
  }
}

std::string SensorCheck::reason(std::size_t s, const std::vector<std::string>& names) const {
  if (!sensors_[s].suspect) return "";
  std::string others;
  for (std::size_t k = 0; k < sensors_.size(); ++k) {
    if (k == s || !sensors_[k].have) continue;
    if (!others.empty()) others += ", ";
    others +=
        (k < names.size() ? names[k] : std::to_string(k)) + " " + fmt(sensors_[k].mean, 3) + " Pa";
  }
  const double m = sensors_[s].mean;
  return "mean innovation " + fmt(m, 3) + " Pa (reads " + (m > 0 ? "wetter" : "drier") +
         " than the model; others: " + (others.empty() ? "none" : others) +
         "); left out of the assimilation";
}

}  // namespace holdwatch::predictor
