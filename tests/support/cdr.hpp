#pragma once
// A CDR payload (as the match log stores it: the RTPS serialised payload) decoded with the
// generated type support of its contract.

#include <fourlegs/comms/topics.hpp>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace fourlegs::testing {

template <class T>
T decode_cdr(const std::string& data) {
  typename comms::TopicTraits<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(data.size()));
  std::memcpy(payload.data, data.data(), data.size());
  payload.length = static_cast<uint32_t>(data.size());
  T sample;
  EXPECT_TRUE(type.deserialize(&payload, &sample)) << "a payload of " << data.size() << " bytes did not decode";
  return sample;
}

}  // namespace fourlegs::testing
