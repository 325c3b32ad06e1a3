// Makes a "foreign" bag with the rosbag API directly, the way another ship's IMU driver would
// record it: sensor_msgs/Imu on its own topic name and rate, Unix stamps, record time a few ms
// after the stamp, its own connection headers (callerid, latching), a /rosout topic of its own;
// no truth, no pressure, no scene. The roll is a sinusoid.
#pragma once

#include <string>

namespace holdwatch::bag_test {

struct ForeignBagSpec {
  std::string imu_topic = "/imu/data";
  double rate_hz = 50;
  double duration_s = 20;
  double start_unix_s = 1700000000.0;
  double roll_amplitude_rad = 0.12;
  double roll_period_s = 11.0;
  double receive_delay_s = 0.003;
};

void makeForeignImuBag(const std::string& path, const ForeignBagSpec& spec = {});

}  // namespace holdwatch::bag_test
