// The sensor check (sim_core/predictor/sensor_check.hpp) on synthetic innovations: a sensor that
// parts from its hold's others is suspect and trusted again once it agrees; a shift every sensor
// shares (a wrong declared moisture) flags none; a hold with one sensor flags none.
#include "sim_core/predictor/sensor_check.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "sim_core/common/random.hpp"

namespace holdwatch::predictor {
namespace {

// Two readings a second for `seconds`, each sensor's innovation = its bias(t) + noise.
template <class Bias>
void feed(SensorCheck& c, std::size_t sensors, double& t, double seconds, Random& rng, Bias bias) {
  for (const double end = t + seconds; t < end; t += 0.5) {
    for (std::size_t s = 0; s < sensors; ++s) c.add(s, t, bias(s, t) + 200 * rng.normal());
  }
}

TEST(SensorCheck, ADriftingSensorIsSuspectAndTrustedAgainOnceItAgrees) {
  SensorCheck c({}, 2);
  Random rng(3);
  double t = 0;
  feed(c, 2, t, 120, rng, [](std::size_t, double) { return 0.0; });
  EXPECT_FALSE(c.suspect(0));
  EXPECT_FALSE(c.suspect(1));
  // Sensor 0 reads 300 Pa wetter than the model, the healthy one 200 Pa drier (the drift's
  // pattern on S1's dry hold): a difference of 500 Pa.
  feed(c, 2, t, 15, rng, [](std::size_t s, double) { return s == 0 ? 300.0 : -200.0; });
  EXPECT_FALSE(c.suspect(0)) << "not before suspect_after";
  // The mean takes about 32 s (window 20 s) to pass 400 Pa, then suspect_after (20 s).
  feed(c, 2, t, 45, rng, [](std::size_t s, double) { return s == 0 ? 300.0 : -200.0; });
  EXPECT_TRUE(c.suspect(0));
  EXPECT_FALSE(c.suspect(1)) << "the healthy sensor disagrees less with the model";
  EXPECT_EQ(c.flagged(0), 1);
  const std::string why = c.reason(0, {"sensor 0", "sensor 1"});
  EXPECT_NE(why.find("wetter"), std::string::npos) << why;
  EXPECT_NE(why.find("left out"), std::string::npos) << why;
  EXPECT_TRUE(c.reason(1, {"sensor 0", "sensor 1"}).empty());
  // Left out, the model follows the healthy sensor: both agree again after agree_after.
  feed(c, 2, t, 50, rng, [](std::size_t, double) { return 0.0; });
  EXPECT_TRUE(c.suspect(0)) << "not before agree_after";
  feed(c, 2, t, 40, rng, [](std::size_t, double) { return 0.0; });
  EXPECT_FALSE(c.suspect(0));
}

TEST(SensorCheck, AShiftEverySensorSharesIsTheCargoNotASensor) {
  SensorCheck c({}, 3);
  Random rng(4);
  double t = 0;
  feed(c, 3, t, 300, rng, [](std::size_t, double) { return -1500.0; });
  for (std::size_t s = 0; s < 3; ++s) EXPECT_FALSE(c.suspect(s)) << s;
}

TEST(SensorCheck, OneSensorCannotTellAFaultFromAWrongMoisture) {
  SensorCheck c({}, 1);
  Random rng(5);
  double t = 0;
  feed(c, 1, t, 300, rng, [](std::size_t, double tt) { return 40 * tt; });
  EXPECT_FALSE(c.suspect(0));
}

TEST(SensorCheck, FaultFreeNoiseFlagsNothingAndBadInputIsIgnored) {
  SensorCheck c({}, 2);
  Random rng(6);
  double t = 0;
  feed(c, 2, t, 3600, rng, [](std::size_t, double) { return 0.0; });
  EXPECT_EQ(c.flagged(0) + c.flagged(1), 0);
  c.add(0, t, std::nan(""));
  c.add(7, t, 1e9);  // no such sensor
  EXPECT_TRUE(std::isfinite(c.mean(0)));
  SensorCheckDef bad;
  bad.window = 0;
  EXPECT_THROW(SensorCheck(bad, 2), std::invalid_argument);
}

}  // namespace
}  // namespace holdwatch::predictor
