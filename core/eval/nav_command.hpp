// What the free-command share takes from a pasillo navigator step: the
// direction the method chose in the scan's vehicle frame, before the set-point's
// clamp and rate limit (NavResult::target_yaw_rad), or "blocked" when the
// navigator reported no way (ND kBlocked, potential kLocalMinimum).
#ifndef PASILLO_CORE_EVAL_NAV_COMMAND_HPP
#define PASILLO_CORE_EVAL_NAV_COMMAND_HPP

#include "core/eval/free_command.hpp"
#include "core/nav/navigator.hpp"

namespace pasillo {
namespace core {

/// The command of one navigator step.
inline Command nav_command(const NavResult& result) {
  const bool blocked =
      result.situation == Situation::kBlocked || result.situation == Situation::kLocalMinimum;
  return Command{blocked, result.target_yaw_rad};
}

}  // namespace core
}  // namespace pasillo

#endif  // PASILLO_CORE_EVAL_NAV_COMMAND_HPP
