/// @file message_round_trip.h
/// A message serialised to bytes and back, as TCPROS carries it, without a roscore (the ROS tests' shared helper).
#pragma once

#include <ros/serialization.h>

#include <cstdint>
#include <vector>

namespace swarm_coverage {

template <class Message>
Message throughTheWire(const Message& message) {
  namespace ser = ros::serialization;
  std::vector<std::uint8_t> buffer(ser::serializationLength(message));
  ser::OStream out(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
  ser::serialize(out, message);
  Message back;
  ser::IStream in(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
  ser::deserialize(in, back);
  return back;
}

}  // namespace swarm_coverage
