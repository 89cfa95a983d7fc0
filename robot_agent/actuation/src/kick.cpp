#include <fourlegs/actuation/kick.hpp>

namespace fourlegs::actuation {

std::string_view kick_name(Kick kick) {
  return kick_from_code(static_cast<int>(kick)) ? ers7::kick_motion(kick).name : "unknown";
}

int kick_duration_frames(Kick kick) { return ers7::kick_motion(kick).length_frames; }

KickVerdict KickExecutor::request(Kick kick) {
  if (kick == Kick::None) return KickVerdict::NoKick;
  if (!kick_from_code(static_cast<std::uint8_t>(kick))) {
    ++invalid_requests_;
    return KickVerdict::NoKick;
  }
  if (busy()) {
    ++requests_while_busy_;
    return KickVerdict::Busy;
  }
  active_ = kick;
  frames_done_ = 0;
  started_this_frame_ = true;
  ++kicks_started_;
  return KickVerdict::Started;
}

Kick KickExecutor::end_frame() {
  const Kick sent = started_this_frame_ ? active_ : Kick::None;
  started_this_frame_ = false;
  if (busy() && ++frames_done_ >= kick_duration_frames(active_)) {
    active_ = Kick::None;
    frames_done_ = 0;
  }
  return sent;
}

int KickExecutor::frames_remaining() const { return busy() ? kick_duration_frames(active_) - frames_done_ : 0; }

}  // namespace fourlegs::actuation
