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

ParamClient::ParamClient(dds::Node& node, std::string client)
    : client_(client.empty() ? "client-" + std::to_string(::getpid()) : std::move(client)) {
  writer_ = node.make_writer<dds::ParamRequestTopic>();
  reader_ = node.make_reader<dds::ParamReplyTopic>(
      [this](const Reply& reply, const eprosima::fastdds::dds::SampleInfo&) {
        if (reply.client() != client_) return;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (pending_.erase(reply.request_id()) == 0) return;  // a duplicate, or not ours
          replies_[reply.request_id()] = reply;
        }
        cv_.notify_all();
      });
}

int ParamClient::servers_matched() const {
  return writer_->matched();
}

uint64_t ParamClient::send(const std::string& node_name, uint8_t operation,
                           const std::vector<std::string>& keys,
                           const std::vector<std::string>& values, bool save) {
  pasillo::msg::ParamRequest request;
  request.client(client_);
  request.node(node_name);
  request.op(operation);
  request.keys(keys);
  request.values(values);
  request.save(save);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    request.request_id(++next_id_);
    pending_[request.request_id()] = request;
  }
  writer_->write(request);
  return request.request_id();
}

bool ParamClient::resend(uint64_t id) {
  pasillo::msg::ParamRequest request;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = pending_.find(id);
    if (it == pending_.end()) return false;
    request = it->second;
  }
  return writer_->write(request);
}

std::optional<Reply> ParamClient::reply(uint64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = replies_.find(id);
  if (it == replies_.end()) return std::nullopt;
  Reply r = it->second;
  replies_.erase(it);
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
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    const auto next = std::min(deadline, Clock::now() + kResend);
    cv_.wait_until(lock, next, [&] { return replies_.count(id) > 0; });
    if (replies_.count(id) > 0) {
      Reply r = replies_[id];
      replies_.erase(id);
      return r;
    }
    if (Clock::now() >= deadline) {
      pending_.erase(id);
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
