#include "live/referee_score.h"

namespace vsss::live {

std::optional<TeamColor> RefereeScore::update(const RefereeCommand& c) {
  if (c.half != half_) {
    half_ = c.half;
    kicked_off_this_half_ = false;
  }
  if (c.foul != Foul::Kickoff) return std::nullopt;
  if (!kicked_off_this_half_ || c.team == TeamColor::None) {
    kicked_off_this_half_ = true;
    return std::nullopt;
  }
  const TeamColor scorer = opponent_of(c.team);
  ++(scorer == TeamColor::Yellow ? yellow_ : blue_);
  return scorer;
}

}  // namespace vsss::live
