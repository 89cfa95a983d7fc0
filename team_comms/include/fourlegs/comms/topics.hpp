#pragma once
// The topics of DESIGN.md, one traits specialisation per message type: the DDS topic name,
// the generated type support and which QoS profile applies (qos.hpp).

#include <fourlegs/idl/actuator_commandPubSubTypes.h>
#include <fourlegs/idl/game_eventPubSubTypes.h>
#include <fourlegs/idl/game_statePubSubTypes.h>
#include <fourlegs/idl/net_faultsPubSubTypes.h>
#include <fourlegs/idl/sensorsPubSubTypes.h>
#include <fourlegs/idl/sim_controlPubSubTypes.h>
#include <fourlegs/idl/team_messagePubSubTypes.h>
#include <fourlegs/idl/world_statePubSubTypes.h>

#include <string_view>

namespace fourlegs::comms {

enum class TopicKind {
  GameState,
  GameEvent,
  TeamMessage,
  Sensors,
  Command,
  World,
  SimControl,
  NetFaults,
};

std::string_view topic_name(TopicKind kind);

template <class T>
struct TopicTraits;

template <>
struct TopicTraits<::fourlegs::GameState> {
  using PubSubType = ::fourlegs::GameStatePubSubType;
  static constexpr TopicKind kind = TopicKind::GameState;
};

template <>
struct TopicTraits<::fourlegs::GameEvent> {
  using PubSubType = ::fourlegs::GameEventPubSubType;
  static constexpr TopicKind kind = TopicKind::GameEvent;
};

template <>
struct TopicTraits<::fourlegs::TeamMessage> {
  using PubSubType = ::fourlegs::TeamMessagePubSubType;
  static constexpr TopicKind kind = TopicKind::TeamMessage;
};

template <>
struct TopicTraits<::fourlegs::SensorFrame> {
  using PubSubType = ::fourlegs::SensorFramePubSubType;
  static constexpr TopicKind kind = TopicKind::Sensors;
};

template <>
struct TopicTraits<::fourlegs::ActuatorCommand> {
  using PubSubType = ::fourlegs::ActuatorCommandPubSubType;
  static constexpr TopicKind kind = TopicKind::Command;
};

template <>
struct TopicTraits<::fourlegs::WorldState> {
  using PubSubType = ::fourlegs::WorldStatePubSubType;
  static constexpr TopicKind kind = TopicKind::World;
};

template <>
struct TopicTraits<::fourlegs::SimControl> {
  using PubSubType = ::fourlegs::SimControlPubSubType;
  static constexpr TopicKind kind = TopicKind::SimControl;
};

template <>
struct TopicTraits<::fourlegs::NetFaults> {
  using PubSubType = ::fourlegs::NetFaultsPubSubType;
  static constexpr TopicKind kind = TopicKind::NetFaults;
};
}  // namespace fourlegs::comms
