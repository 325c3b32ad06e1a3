// Fast DDS CDR deserialization of every holdwatch topic type, as a DataReader does it with the
// fastddsgen TopicDataType (wrapped as the transport registers it, dds_safe_pubsub.hpp), then
// the converter to the plain message. The first byte picks the type; the rest is the serialized
// payload (encapsulation header first). A deserializer may refuse the bytes (false); anything it
// threw would escape into the reader's listener.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <holdwatchPubSubTypes.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "nodes/transport/dds_converters.hpp"
#include "nodes/transport/dds_safe_pubsub.hpp"

namespace {

namespace tr = holdwatch::nodes::transport;
namespace dt = ::holdwatch_dds;

template <class T, class PubSub>
void decode(const std::uint8_t* data, std::size_t size) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  tr::SafePubSubType<PubSub> type;
  T m;
  if (!type.deserialize(&payload, &m)) return;
  try {
    tr::DdsConverter::fromMessage(m);
  } catch (const std::invalid_argument&) {
    // A value the plain message cannot hold: refused.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > (1u << 20)) return 0;
  const std::uint8_t* p = data + 1;
  const std::size_t n = size - 1;
  switch (data[0] % 9) {
    case 0: decode<dt::sensor_msgs::Imu, dt::sensor_msgs::ImuPubSubType>(p, n); break;
    case 1: decode<dt::sensor_msgs::FluidPressure, dt::sensor_msgs::FluidPressurePubSubType>(p, n); break;
    case 2: decode<dt::diagnostic_msgs::DiagnosticArray, dt::diagnostic_msgs::DiagnosticArrayPubSubType>(p, n); break;
    case 3: decode<dt::rosgraph_msgs::Clock, dt::rosgraph_msgs::ClockPubSubType>(p, n); break;
    case 4: decode<dt::holdwatch_msgs::CargoState, dt::holdwatch_msgs::CargoStatePubSubType>(p, n); break;
    case 5: decode<dt::holdwatch_msgs::CargoForecast, dt::holdwatch_msgs::CargoForecastPubSubType>(p, n); break;
    case 6: decode<dt::holdwatch_msgs::StabilityWarning, dt::holdwatch_msgs::StabilityWarningPubSubType>(p, n); break;
    case 7: decode<dt::holdwatch_msgs::StabilityAck, dt::holdwatch_msgs::StabilityAckPubSubType>(p, n); break;
    default: decode<dt::holdwatch_msgs::Truth, dt::holdwatch_msgs::TruthPubSubType>(p, n); break;
  }
  return 0;
}
