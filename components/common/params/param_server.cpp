// ParamServer: requests, whole-set validation, apply, event, save (see param_server.hpp).
#include "components/common/params/param_server.hpp"

#include <chrono>

#include "components/common/dds/topics.hpp"
#include "components/common/params/param_text.hpp"
#include "components/common/params/yaml_values.hpp"

namespace pasillo {
namespace params {
namespace {

namespace op = pasillo::msg::ParamRequest_Constants;
constexpr std::size_t kRememberedClients = 32;  // last replies kept for re-sends

pasillo::msg::ParamDescription to_msg(const ParamInfo& info) {
  pasillo::msg::ParamDescription d;
  d.key(info.key);
  d.type(info.type);
  d.unit(info.unit);
  d.range(info.range);
  d.default_value(info.default_value);
  d.value(info.value);
  d.doc(info.doc);
  d.read_only(info.read_only);
  return d;
}

builtin_interfaces::msg::Time now_stamp() {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  builtin_interfaces::msg::Time t;
  t.sec(static_cast<int32_t>(ns / 1000000000));
  t.nanosec(static_cast<uint32_t>(ns % 1000000000));
  return t;
}

}  // namespace

ParamServer::ParamServer(dds::Node& node, ParamServerOptions options,
                         std::unique_ptr<ConfigValue> initial,
                         std::unique_ptr<ConfigValue> defaults, ErasedHooks hooks,
                         std::shared_ptr<spdlog::logger> log)
    : options_(std::move(options)),
      hooks_(std::move(hooks)),
      log_(std::move(log)),
      running_(std::move(initial)),
      defaults_(std::move(defaults)) {
  reply_writer_ = node.make_writer<dds::ParamReplyTopic>();
  event_writer_ = node.make_writer<dds::ParamEventsTopic>();
  node.make_reader<dds::ParamRequestTopic>(
      [this](const pasillo::msg::ParamRequest& request, const eprosima::fastdds::dds::SampleInfo&) {
        if (request.node() != options_.node) return;
        const pasillo::msg::ParamReply reply = handle(request);
        reply_writer_->write(reply);
      });
}

uint64_t ParamServer::changes_applied() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return applied_;
}

pasillo::msg::ParamReply ParamServer::handle(const pasillo::msg::ParamRequest& request) {
  std::lock_guard<std::mutex> lock(mutex_);
  // A re-send of the client's last request (its reply was lost, or not matched yet) gets
  // the same answer: a set is applied once.
  const auto last = last_reply_.find(request.client());
  if (last != last_reply_.end() && last->second.request_id() == request.request_id()) {
    return last->second;
  }
  pasillo::msg::ParamReply reply = answer(request);
  // Only in-flight requests are re-sent: a bounded memory of clients is enough (a forgotten
  // re-send of a set is applied again, which changes nothing).
  if (last_reply_.size() >= kRememberedClients) last_reply_.clear();
  last_reply_[request.client()] = reply;
  return reply;
}

pasillo::msg::ParamReply ParamServer::answer(const pasillo::msg::ParamRequest& request) {
  pasillo::msg::ParamReply reply;
  reply.request_id(request.request_id());
  reply.client(request.client());
  reply.node(options_.node);
  reply.accepted(true);
  if (hooks_.observe) hooks_.observe(running_->data());
  switch (request.op()) {
    case op::OP_LIST: describe({}, &reply); break;
    case op::OP_DESCRIBE:
    case op::OP_GET:
      if (request.keys().empty()) {
        reply.accepted(false);
        reply.reason("no key named");
        break;
      }
      describe(request.keys(), &reply);
      break;
    case op::OP_SET: set(request, &reply); break;
    default:
      reply.accepted(false);
      reply.reason("unknown operation " + std::to_string(request.op()));
      break;
  }
  if (!reply.accepted()) reply.params().clear();
  return reply;
}

void ParamServer::describe(const std::vector<std::string>& keys, pasillo::msg::ParamReply* reply) {
  std::vector<ParamInfo> all = describe_all(*options_.table, running_->data(), defaults_->data());
  for (ParamInfo& info : all) {
    if (read_only_rule(options_.read_only, info.key) != nullptr) info.read_only = true;
  }
  if (keys.empty()) {
    for (const ParamInfo& info : all) reply->params().push_back(to_msg(info));
    return;
  }
  for (const std::string& key : keys) {
    bool found = false;
    for (const ParamInfo& info : all) {
      if (info.key != key) continue;
      reply->params().push_back(to_msg(info));
      found = true;
    }
    if (!found) {
      reply->accepted(false);
      reply->reason(key + ": unknown key");
      return;
    }
  }
}

void ParamServer::set(const pasillo::msg::ParamRequest& request, pasillo::msg::ParamReply* reply) {
  const bool save_asked = request.save();
  if (request.values().size() != request.keys().size()) {
    reply->accepted(false);
    reply->reason("keys and values differ in number");
    return;
  }
  if (save_asked && options_.yaml_file.empty()) {
    reply->accepted(false);
    reply->reason("cannot save: the node was started without a configuration file");
    return;
  }
  std::vector<Assignment> assignments;
  for (std::size_t i = 0; i < request.keys().size(); ++i) {
    assignments.push_back(Assignment{request.keys()[i], request.values()[i]});
  }
  UpdateResult result;
  std::unique_ptr<ConfigValue> next = running_->clone();
  if (assignments.empty() && save_asked) {
    result.accepted = true;  // save the running values alone
  } else {
    result = apply_assignments(*options_.table, running_->data(), next->data(), assignments,
                               options_.read_only, hooks_.validate);
  }
  if (!result.accepted) {
    reply->accepted(false);
    reply->reason(result.reason);
    log_->warn("param_refused client={} reason=\"{}\"", request.client(), result.reason);
    return;
  }
  if (!result.changes.empty()) {
    hooks_.apply(next->data());  // the component's clean point
    running_ = std::move(next);
    ++applied_;
    for (const Change& c : result.changes) {
      log_->info("param_set client={} key={} old={} new={}", request.client(), c.key, c.old_value,
                 c.new_value);
    }
    publish_event(request, result.changes);
  }
  std::string error;
  if (save_asked && !save(&error)) {
    reply->reason("applied, not saved: " + error);
  } else if (save_asked) {
    log_->info("param_saved file={}", options_.yaml_file);
  }
  if (!request.keys().empty()) describe(request.keys(), reply);
  reply->accepted(true);
}

void ParamServer::publish_event(const pasillo::msg::ParamRequest& request,
                                const std::vector<Change>& changes) {
  pasillo::msg::ParamEvent event;
  event.stamp(now_stamp());
  event.node(options_.node);
  event.who(request.client());
  event.request_id(request.request_id());
  for (const Change& c : changes) {
    pasillo::msg::ParamChange change;
    change.key(c.key);
    change.old_value(c.old_value);
    change.new_value(c.new_value);
    event.changes().push_back(change);
  }
  event_writer_->write(event);
}

bool ParamServer::save(std::string* error) {
  // Every key the file has gets its running value; a key it lacks is added only when
  // its running value is not the default (the file stays as short as it was). Read-only
  // keys are left as written (their running value may be a command-line override).
  std::vector<YamlValue> values;
  for (const ParamInfo& info : describe_all(*options_.table, running_->data(), defaults_->data())) {
    if (info.type == "text") continue;  // the loader's own keys: left as written
    if (read_only_rule(options_.read_only, info.key) != nullptr) continue;
    values.push_back(YamlValue{info.key, info.value, info.value != info.default_value});
  }
  return save_yaml_values(options_.yaml_file, values, error);
}

}  // namespace params
}  // namespace pasillo
