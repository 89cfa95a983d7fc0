#include <fourlegs/comms/topics.hpp>

namespace fourlegs::comms {

std::string_view topic_name(TopicKind kind) {
  switch (kind) {
    case TopicKind::GameState: return "gc/state";
    case TopicKind::GameEvent: return "gc/event";
    case TopicKind::TeamMessage: return "team/message";
    case TopicKind::Sensors: return "sim/sensors";
    case TopicKind::Command: return "robot/command";
    case TopicKind::World: return "sim/world";
    case TopicKind::SimControl: return "sim/control";
    case TopicKind::NetFaults: return "net/faults";
  }
  return "unknown";
}

}  // namespace fourlegs::comms
