#pragma once
// A message of the match log decoded back into its contract: the CDR payload (the RTPS
// serialised payload the recorder stored) through the generated type support, then the same
// range checks a reader of the live topic applies. A log is input like any other: a payload that
// does not decode, or decodes into nonsense, is nullopt, never a crash.

#include <fourlegs/comms/topics.hpp>
#include <fourlegs/comms/validation.hpp>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>
#include <optional>
#include <string_view>

namespace fourlegs::record {

template <class T>
std::optional<T> decode_cdr(std::string_view data) {
  if (data.empty() || data.size() > UINT32_MAX) return std::nullopt;
  typename comms::TopicTraits<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(data.size()));
  std::memcpy(payload.data, data.data(), data.size());
  payload.length = static_cast<uint32_t>(data.size());
  T sample;
  try {
    if (!type.deserialize(&payload, &sample)) return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;  // fastcdr throws on a payload shorter than its fields
  }
  if (comms::validate(sample)) return std::nullopt;
  return sample;
}

}  // namespace fourlegs::record
