// A fastddsgen TopicDataType whose deserialize() refuses bad bytes instead of throwing.
//
// The generated deserialize() catches only Fast CDR's NotEnoughMemoryException; a payload with
// a bad encapsulation header makes Fast CDR throw BadParamException, which escapes through the
// DataReader into the listener and terminates the node (found by tests/fuzz/fuzz_dds_messages).
// A refused sample (false) is dropped by Fast DDS like any other undecodable one.
#pragma once

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <new>

namespace holdwatch::nodes::transport {

template <class PubSubType>
class SafePubSubType : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSubType::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    } catch (const std::bad_alloc&) {
      return false;
    }
  }
};

}  // namespace holdwatch::nodes::transport
