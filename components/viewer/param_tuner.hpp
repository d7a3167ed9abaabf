// ParamTuner: the viewer's side of tuning one navigator, free of DDS entities (unit
// tested): which keys it shows, their descriptions from the node's list reply, the key
// selected, the text a + / - press asks the node to set (a step from the key's range;
// never clamped: the node's refusal is what the operator sees), and the status line the
// replies leave. ParamSession sends what it asks and hands the replies back.
#ifndef PASILLO_COMPONENTS_VIEWER_PARAM_TUNER_HPP
#define PASILLO_COMPONENTS_VIEWER_PARAM_TUNER_HPP

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "components/viewer/view_model.hpp"
#include "pasillo/msg/ParamEvent.h"
#include "pasillo/msg/ParamReply.h"

namespace pasillo {
namespace viewer {

/// The navigator keys the viewer shows and steps: the safety radius and the ND gains.
const std::vector<std::string>& tuned_keys();
/// A + / - step for a range text ("[0, 5]; 0 = off", "(0, 20]"): the 1-2-5 value nearest
/// a hundredth of the span; 0.01 when the text has no two finite bounds.
double step_for_range(const std::string& range);
/// value + direction * step as a node parses it ("2.7"), rounded to the step's decimals.
std::string stepped_text(double value, double step, int direction);

/// One key's change asked of the node.
struct ParamChangeRequest {
  std::string key;
  std::string old_value;
  std::string new_value;
};

/// What the viewer knows of one navigator's parameters.
class ParamTuner {
 public:
  /// Tunes node (the shown navigator); true when it is a new one (to be listed).
  bool follow(const std::string& node);
  /// The node's list reply: the tuned keys it has, their values and steps.
  void take_list(const pasillo::msg::ParamReply& reply);
  /// An accepted or refused set of change; the status line says which and why.
  void take_set(const ParamChangeRequest& change, const pasillo::msg::ParamReply& reply);
  /// An event of the tuned node: its shown values take the new ones (a change by another
  /// client than self also sets the status line); true when it changed a shown key.
  bool take_event(const pasillo::msg::ParamEvent& event, const std::string& self);
  /// No reply from the node in timeout_s [s] to what (list / the set of key).
  void no_reply(const std::string& what, double timeout_s);
  /// The next (direction +1) or previous (-1) shown key.
  void select(int direction);
  /// The set a + (direction +1) or - (-1) press asks for; nullopt (with the status line
  /// saying why) when there is nothing to step.
  std::optional<ParamChangeRequest> step(int direction);
  /// Marks a request out (waiting) or answered.
  void set_waiting(bool waiting) { view_.waiting = waiting; }
  /// Sets the status line.
  void say(const std::string& text, bool refused);
  /// What the panel draws.
  const TuningView& view() const { return view_; }

 private:
  TuningView view_;
};

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_PARAM_TUNER_HPP
