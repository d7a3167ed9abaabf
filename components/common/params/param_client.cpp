// ParamClient: requests with re-sends until answered (see param_client.hpp).
#include "components/common/params/param_client.hpp"

#include <unistd.h>

#include <chrono>
#include <thread>

#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace params {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kResend{500};
namespace op = pasillo::msg::ParamRequest_Constants;

}  // namespace

ParamClient::ParamClient(dds::Node& node, std::string client) : state_(std::make_shared<State>()) {
  state_->client = client.empty() ? "client-" + std::to_string(::getpid()) : std::move(client);
  writer_ = node.make_writer<dds::ParamRequestTopic>();
  reader_ = node.make_reader<dds::ParamReplyTopic>(
      [state = state_](const Reply& reply, const eprosima::fastdds::dds::SampleInfo&) {
        if (reply.client() != state->client) return;
        {
          std::lock_guard<std::mutex> lock(state->mutex);
          if (state->pending.erase(reply.request_id()) == 0) return;  // a duplicate, not ours
          state->replies[reply.request_id()] = reply;
        }
        state->cv.notify_all();
      });
}

int ParamClient::servers_matched() const {
  return writer_->matched();
}

uint64_t ParamClient::send(const std::string& node_name, uint8_t operation,
                           const std::vector<std::string>& keys,
                           const std::vector<std::string>& values, bool save) {
  pasillo::msg::ParamRequest request;
  request.client(state_->client);
  request.node(node_name);
  request.op(operation);
  request.keys(keys);
  request.values(values);
  request.save(save);
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    request.request_id(++state_->next_id);
    state_->pending[request.request_id()] = request;
  }
  writer_->write(request);
  return request.request_id();
}

bool ParamClient::resend(uint64_t id) {
  pasillo::msg::ParamRequest request;
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    const auto it = state_->pending.find(id);
    if (it == state_->pending.end()) return false;
    request = it->second;
  }
  return writer_->write(request);
}

std::optional<Reply> ParamClient::reply(uint64_t id) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  const auto it = state_->replies.find(id);
  if (it == state_->replies.end()) return std::nullopt;
  Reply r = it->second;
  state_->replies.erase(it);
  return r;
}

std::optional<Reply> ParamClient::call(const std::string& node_name, uint8_t operation,
                                       const std::vector<std::string>& keys,
                                       const std::vector<std::string>& values, bool save,
                                       double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_s));
  // A request written before any server matched is lost (volatile): wait for one first,
  // and for the reply reader to match the servers' writers.
  while (Clock::now() < deadline && (writer_->matched() == 0 || reader_->matched() == 0)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const uint64_t id = send(node_name, operation, keys, values, save);
  State& s = *state_;
  std::unique_lock<std::mutex> lock(s.mutex);
  while (true) {
    const auto next = std::min(deadline, Clock::now() + kResend);
    s.cv.wait_until(lock, next, [&] { return s.replies.count(id) > 0; });
    if (s.replies.count(id) > 0) {
      Reply r = s.replies[id];
      s.replies.erase(id);
      return r;
    }
    if (Clock::now() >= deadline) {
      s.pending.erase(id);
      return std::nullopt;
    }
    lock.unlock();
    resend(id);
    lock.lock();
  }
}

std::optional<Reply> ParamClient::list(const std::string& node_name, double timeout_s) {
  return call(node_name, op::OP_LIST, {}, {}, false, timeout_s);
}

std::optional<Reply> ParamClient::get(const std::string& node_name,
                                      const std::vector<std::string>& keys, double timeout_s) {
  return call(node_name, op::OP_GET, keys, {}, false, timeout_s);
}

std::optional<Reply> ParamClient::set(
    const std::string& node_name, const std::vector<std::pair<std::string, std::string>>& values,
    bool save, double timeout_s) {
  std::vector<std::string> keys;
  std::vector<std::string> texts;
  for (const auto& kv : values) {
    keys.push_back(kv.first);
    texts.push_back(kv.second);
  }
  return call(node_name, op::OP_SET, keys, texts, save, timeout_s);
}

}  // namespace params
}  // namespace pasillo
