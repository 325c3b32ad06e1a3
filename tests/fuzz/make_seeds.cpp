// Writes the seed inputs of tests/fuzz/corpus/ from the project's own encoders and writers:
//   fuzz_make_seeds <corpus dir>
// Seeds are named seed-*; the committed corpus was made with this program (crash-* files are
// the inputs of crashes found by fuzzing, kept as regressions). Scene seeds are the repository's
// scene files (copied by scripts/fuzz.sh --seeds).
#include <fastdds/rtps/common/SerializedPayload.h>
#include <holdwatchPubSubTypes.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "nodes/bag/lcm_log.hpp"
#include "nodes/bag/rosbag_writer.hpp"
#include "nodes/bridge/alert_sentences.hpp"
#include "nodes/bridge/iec61162_450.hpp"
#include "nodes/transport/dds_converters.hpp"
#include "nodes/transport/lcm_converters.hpp"
#include "nodes/transport/ros_converters.hpp"
#include "sample_messages.hpp"

namespace {

namespace fs = std::filesystem;
namespace m = holdwatch::nodes::msg;
namespace tr = holdwatch::nodes::transport;
namespace ts = holdwatch::test_support;
namespace b = holdwatch::nodes::bag;
namespace nmea = holdwatch::bridge::nmea;
namespace dt = ::holdwatch_dds;

fs::path root;

void put(const std::string& target, const std::string& name, const std::string& bytes) {
  const fs::path dir = root / target;
  fs::create_directories(dir);
  std::ofstream(dir / ("seed-" + name), std::ios::binary) << bytes;
}

template <class Plain, class DdsPubSub>
void messageSeeds(int selector, const char* name) {
  for (int i : {0, 2}) {
    const Plain plain = ts::sample<Plain>(i);
    const std::string tag = std::string(name) + "-" + std::to_string(i);
    const std::string sel(1, static_cast<char>(selector));
    {
      const auto r = tr::RosConverter::to_message(plain);
      std::vector<std::uint8_t> buf(ros::serialization::serializationLength(r));
      ros::serialization::OStream s(buf.data(), static_cast<std::uint32_t>(buf.size()));
      ros::serialization::serialize(s, r);
      put("ros_messages", tag, sel + std::string(buf.begin(), buf.end()));
    }
    {
      const auto l = tr::LcmConverter::to_message(plain);
      std::vector<std::uint8_t> buf(static_cast<std::size_t>(l.getEncodedSize()));
      l.encode(buf.data(), 0, l.getEncodedSize());
      put("lcm_messages", tag,
          sel + std::string(buf.begin() + 8, buf.end()));  // without the fingerprint
    }
    {
      auto d = tr::DdsConverter::to_message(plain);
      DdsPubSub type;
      eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&d)());
      type.serialize(&d, &payload);
      put("dds_messages", tag,
          sel + std::string(reinterpret_cast<const char*>(payload.data), payload.length));
    }
  }
}

std::string fileBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds <corpus dir>\n");
    return 2;
  }
  root = argv[1];
  // Selectors as in fuzz_{ros,lcm,dds}_messages.cpp.
  messageSeeds<m::Imu, dt::sensor_msgs::ImuPubSubType>(0, "imu");
  messageSeeds<m::FluidPressure, dt::sensor_msgs::FluidPressurePubSubType>(1, "fluid_pressure");
  messageSeeds<m::DiagnosticArray, dt::diagnostic_msgs::DiagnosticArrayPubSubType>(
      2, "diagnostic_array");
  messageSeeds<m::Clock, dt::rosgraph_msgs::ClockPubSubType>(3, "clock");
  messageSeeds<m::CargoState, dt::holdwatch_msgs::CargoStatePubSubType>(4, "cargo_state");
  messageSeeds<m::CargoForecast, dt::holdwatch_msgs::CargoForecastPubSubType>(5, "cargo_forecast");
  messageSeeds<m::StabilityWarning, dt::holdwatch_msgs::StabilityWarningPubSubType>(
      6, "stability_warning");
  messageSeeds<m::StabilityAck, dt::holdwatch_msgs::StabilityAckPubSubType>(7, "stability_ack");
  messageSeeds<m::Truth, dt::holdwatch_msgs::TruthPubSubType>(8, "truth");

  // Small recordings: a scene, then one of each message; every rosbag compression.
  const fs::path tmp =
      fs::temp_directory_path() / ("holdwatch_seeds." + std::to_string(::getpid()));
  fs::create_directories(tmp);
  auto fill = [](b::BagSink& w) {
    w.writeScene("name: seed\n");
    w.write("/clock", b::AnyMessage(ts::sample<m::Clock>(1)));
    w.write("/hull/imu", b::AnyMessage(ts::sample<m::Imu>(1)));
    w.write("/hold/1/pore_pressure/0", b::AnyMessage(ts::sample<m::FluidPressure>(1)));
    w.write("/cargo/1/state", b::AnyMessage(ts::sample<m::CargoState>(1)));
    w.write("/cargo/forecast", b::AnyMessage(ts::sample<m::CargoForecast>(1)));
    w.write("/stability/warning", b::AnyMessage(ts::sample<m::StabilityWarning>(1)));
    w.write("/stability/ack", b::AnyMessage(ts::sample<m::StabilityAck>(1)));
    w.write("/diagnostics", b::AnyMessage(ts::sample<m::DiagnosticArray>(1)));
    w.write("/truth/state", b::AnyMessage(ts::sample<m::Truth>(1)));
  };
  for (const auto& [c, name] :
       {std::pair{b::Compression::kNone, "none"}, std::pair{b::Compression::kLz4, "lz4"},
        std::pair{b::Compression::kBz2, "bz2"}}) {
    const fs::path p = tmp / "seed.bag";
    b::RosBagWriter w(p.string(), {c, 1024});
    fill(w);
    w.close();
    put("bag_reader", std::string("rosbag-") + name + ".bag", fileBytes(p));
  }
  {
    const fs::path p = tmp / "seed.lcmlog";
    b::LcmLogWriter w(p.string());
    fill(w);
    w.close();
    put("bag_reader", "lcm.lcmlog", fileBytes(p));
  }
  fs::remove_all(tmp);

  // IEC 61162 sentences and an IEC 61162-450 datagram.
  namespace br = holdwatch::bridge;
  nmea::AlfSentence alf;
  alf.alert_id = 10001;
  alf.instance = 1;
  alf.time_unix_s = 1700000000;
  alf.text = "CARGO LIQUEFACTION";
  nmea::AcnSentence acn;
  acn.alert_id = 10001;
  acn.instance = 1;
  acn.time_of_day_s = 3600.5;
  const std::string s_alf = *nmea::encode_alf("II", alf).value;
  const std::string s_acn = *nmea::encode_acn("II", acn, 1700000000).value;
  const std::string s_hrm = "$IIHRM,-2.5,12.0,3.1,2.9,A,4.0,3.5,120000.00,,*";
  const std::string hrm_body = s_hrm.substr(1, s_hrm.size() - 2);
  char cs[8];
  std::snprintf(cs, sizeof cs, "%02X\r\n", nmea::checksum(hrm_body));
  put("nmea", "alf.txt", s_alf);
  put("nmea", "acn.txt", s_acn);
  put("nmea", "hrm.txt", s_hrm + cs);
  br::iec450::Framer framer("II0001");
  put("nmea", "udpbc.bin", framer.frame({s_alf, s_acn}, 1700000000));
  // The allow-list's decisions (fuzz_nmea's list admits ACN from II0001@10.0.0.5 and HRM from
  // HE0001@10.0.0.7): an admitted ACN and HRM, a spoofed SFI, no tag block, a tag block without
  // s:, a broken tag block, a bad sentence checksum inside a good tag block, allow-list entries.
  const auto line = [](const std::string& sfi, const std::string& sentence) {
    br::iec450::Line l;
    l.tag.source = sfi;
    l.tag.line_count = 1;
    l.tag.unix_time_s = 1700000000;
    l.sentence = sentence;
    return l;
  };
  const std::string s_hrm_line = s_hrm + cs;
  put("nmea", "allow-acn.bin", br::iec450::encode_datagram({line("II0001", s_acn)}));
  put("nmea", "allow-hrm.bin", br::iec450::encode_datagram({line("HE0001", s_hrm_line)}));
  put("nmea", "spoofed-sfi.bin",
      br::iec450::encode_datagram({line("II0001", s_acn), line("XX9999", s_acn)}));
  put("nmea", "no-tag-block.bin",
      std::string(br::iec450::kHeader, br::iec450::kHeaderSize) + s_acn);
  put("nmea", "tag-without-source.bin", br::iec450::encode_datagram({line("", s_acn)}));
  std::string broken = br::iec450::encode_datagram({line("II0001", s_acn)});
  broken[broken.find('*') + 1] = broken[broken.find('*') + 1] == '0' ? '1' : '0';
  put("nmea", "tag-bad-checksum.bin", broken);
  put("nmea", "tag-unterminated.bin",
      std::string(br::iec450::kHeader, br::iec450::kHeaderSize) + "\\s:II0001*00" + s_acn);
  std::string bad_sentence = s_acn;
  bad_sentence[bad_sentence.find('*') + 1] =
      bad_sentence[bad_sentence.find('*') + 1] == '0' ? '1' : '0';
  put("nmea", "sentence-bad-checksum.bin",
      br::iec450::encode_datagram({line("II0001", bad_sentence)}));
  put("nmea", "allow-entries.txt",
      "II0001@10.0.0.5\nIN0002@10.0.0.5:10110\nii0001@10.0.0.5\nII0001@10.0.0\nII0001@255.255.255."
      "255\n"
      "II0001@10.0.0.5:0\nII0001@10.0.0.5:65536\nII0001\n@\n");
  return 0;
}
