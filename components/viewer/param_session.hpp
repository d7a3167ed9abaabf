// ParamSession: the viewer's requests to the shown navigator's ParamServer, never
// waiting: a request is sent once (ParamClient::send), and every call of poll() takes
// its reply if it came or re-sends it every 0.5 s; a set is given up after 10 s (the
// status line says so), a list is re-sent until the node answers (a navigator without
// a parameter service: nothing is shown, the box stays hidden). It lists
// the node when it is first shown and again after each of its rt/param_events, and
// sends the set of a + / - key (one request out at a time). The ParamTuner holds what
// is shown.
#ifndef PASILLO_COMPONENTS_VIEWER_PARAM_SESSION_HPP
#define PASILLO_COMPONENTS_VIEWER_PARAM_SESSION_HPP

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "components/common/params/param_client.hpp"
#include "components/viewer/param_tuner.hpp"

namespace pasillo {
namespace viewer {

/// One viewer's parameter requests.
class ParamSession {
 public:
  using Clock = std::chrono::steady_clock;
  /// Requests go through client (which outlives this).
  ParamSession(params::ParamClient& client, std::shared_ptr<spdlog::logger> log);

  /// Tunes node (the shown navigator; "" none): a new one is listed.
  void follow(const std::string& node, Clock::time_point now);
  /// An rt/param_events sample: the tuned node's values are listed again.
  void take_event(const pasillo::msg::ParamEvent& event, Clock::time_point now);
  /// The next (+1) or previous (-1) key.
  void select(int direction) { tuner_.select(direction); }
  /// Steps the selected key up (+1) or down (-1): sends the set.
  void step(int direction, Clock::time_point now);
  /// Takes a reply, re-sends, or gives up; returns at once.
  void poll(Clock::time_point now);
  /// What the panel draws.
  const TuningView& view() const { return tuner_.view(); }

 private:
  struct Request {
    uint64_t id = 0;
    bool is_set = false;  // else a list
    ParamChangeRequest change;
    Clock::time_point sent;
    Clock::time_point last_send;
  };
  void send_list(Clock::time_point now);
  void log_status();

  params::ParamClient& client_;
  std::shared_ptr<spdlog::logger> log_;
  ParamTuner tuner_;
  std::optional<Request> out_;  // the request awaiting its reply
  bool list_due_ = false;       // list once the request out is answered
  std::string logged_status_;
};

}  // namespace viewer
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_VIEWER_PARAM_SESSION_HPP
