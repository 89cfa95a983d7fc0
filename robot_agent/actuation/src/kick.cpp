#include <fourlegs/actuation/kick.hpp>

namespace fourlegs::actuation {

std::optional<Kick> kick_from_code(std::uint8_t code) {
  if (code > kLastKickCode) return std::nullopt;
  return static_cast<Kick>(code);
}

std::string_view kick_name(Kick kick) {
  switch (kick) {
    case Kick::None: return "none";
    case Kick::PawKick: return "paw kick";
    case Kick::UpennLeft: return "UPenn left side swipe";
    case Kick::UpennRight: return "UPenn right side swipe";
    case Kick::HeadTap: return "head tap";
    case Kick::NubotForward: return "NUBot forward kick";
    case Kick::SoftTap: return "soft tap";
    case Kick::GapKick: return "gap kick";
    case Kick::Release: return "release";
  }
  return "unknown";
}

int kick_duration_frames(Kick kick) {
  switch (kick) {
    case Kick::None: return 0;
    case Kick::PawKick: return kPawKickFrames;
    case Kick::UpennLeft:
    case Kick::UpennRight: return kUpennSideSwipeFrames;
    case Kick::HeadTap: return kHeadTapFrames;
    case Kick::NubotForward: return kNubotForwardKickFrames;
    case Kick::SoftTap: return kSoftTapFrames;
    case Kick::GapKick: return kGapKickFrames;
    case Kick::Release: return kReleaseFrames;
  }
  return 0;
}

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
