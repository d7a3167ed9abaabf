// ParamSession: non-blocking requests to the shown navigator (see param_session.hpp).
#include "components/viewer/param_session.hpp"

namespace pasillo {
namespace viewer {
namespace {

namespace op = pasillo::msg::ParamRequest_Constants;
constexpr std::chrono::milliseconds kResend{500};  // as ParamClient::call
constexpr double kTimeoutS = 10.0;                 // then the status line says so

}  // namespace

ParamSession::ParamSession(params::ParamClient& client, std::shared_ptr<spdlog::logger> log)
    : client_(client), log_(std::move(log)) {}

void ParamSession::follow(const std::string& node, Clock::time_point now) {
  if (!tuner_.follow(node)) return;
  out_.reset();  // a reply of the previous node is dropped by id
  log_->info("param_follow node={}", node);
  send_list(now);
}

void ParamSession::take_event(const pasillo::msg::ParamEvent& event, Clock::time_point now) {
  if (event.node() != view().node) return;
  tuner_.take_event(event, client_.client());
  if (out_) {
    list_due_ = true;
  } else {
    send_list(now);
  }
  log_status();
}

void ParamSession::step(int direction, Clock::time_point now) {
  if (out_ && out_->is_set) {
    tuner_.say("waiting for " + view().node + "'s reply to " + out_->change.key, true);
    log_status();
    return;
  }
  const std::optional<ParamChangeRequest> change = tuner_.step(direction);
  if (change) {
    if (out_) list_due_ = true;  // a list out is dropped: listed again after the set
    Request r;
    r.id = client_.send(view().node, op::OP_SET, {change->key}, {change->new_value}, false);
    r.is_set = true;
    r.change = *change;
    r.sent = r.last_send = now;
    out_ = r;
    tuner_.set_waiting(true);
    log_->info("param_set node={} key={} old={} new={} request={}", view().node, change->key,
               change->old_value, change->new_value, r.id);
  }
  log_status();
}

void ParamSession::poll(Clock::time_point now) {
  if (!out_) return;
  if (const std::optional<params::Reply> reply = client_.reply(out_->id)) {
    const Request done = *out_;
    out_.reset();
    tuner_.set_waiting(false);
    if (done.is_set) {
      tuner_.take_set(done.change, *reply);
      log_->info("param_reply node={} key={} accepted={} reason=\"{}\"", view().node,
                 done.change.key, reply->accepted(), reply->reason());
    } else {
      tuner_.take_list(*reply);
      log_->info("param_list node={} accepted={} keys={}", view().node, reply->accepted(),
                 view().params.size());
    }
    if (list_due_) send_list(now);
  } else if (out_->is_set && now - out_->sent > std::chrono::duration<double>(kTimeoutS)) {
    tuner_.no_reply("the set of " + out_->change.key, kTimeoutS);
    out_.reset();
    tuner_.set_waiting(false);
    if (list_due_) send_list(now);
  } else if (now - out_->last_send >= kResend) {
    client_.resend(out_->id);  // a re-send is answered, not applied twice
    out_->last_send = now;
  }
  log_status();
}

void ParamSession::send_list(Clock::time_point now) {
  list_due_ = false;
  Request r;
  r.id = client_.send(view().node, op::OP_LIST, {}, {}, false);
  r.sent = r.last_send = now;
  out_ = r;
  tuner_.set_waiting(true);
}

void ParamSession::log_status() {
  if (view().status == logged_status_) return;
  logged_status_ = view().status;
  log_->info("param_status node={} refused={} text=\"{}\"", view().node, view().refused,
             logged_status_);
}

}  // namespace viewer
}  // namespace pasillo
