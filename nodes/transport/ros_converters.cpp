#include "nodes/transport/ros_converters.hpp"

namespace holdwatch::nodes::transport {

template struct Converter<RosWire>;

}  // namespace holdwatch::nodes::transport
