// ParamServer: one node's parameters over DDS (docs/PARAMS_LIVE.md). It answers the
// rt/param_request samples addressed to its node name on rt/param_reply: list, describe,
// get, and set (several keys at once), validated whole on a copy of the running struct
// (the table's ranges and rules, the struct's validate(), the node's read-only keys).
// An accepted set is handed to the component's apply callback, which applies it at its
// clean point (a navigator: between two scans) before the reply goes out; the change is
// then published on rt/param_events, and on request written back to the node's YAML file.
#ifndef PASILLO_COMPONENTS_COMMON_PARAMS_PARAM_SERVER_HPP
#define PASILLO_COMPONENTS_COMMON_PARAMS_PARAM_SERVER_HPP

#include <spdlog/spdlog.h>

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "components/common/dds/node.hpp"
#include "components/common/params/param_update.hpp"
#include "core/common/params.hpp"
#include "pasillo/msg/ParamEventPubSubTypes.h"
#include "pasillo/msg/ParamReplyPubSubTypes.h"
#include "pasillo/msg/ParamRequestPubSubTypes.h"

namespace pasillo {
namespace params {

/// What a node serves.
struct ParamServerOptions {
  std::string node;                     ///< its name: requests addressed to it are answered
  const core::ParamTable* table;        ///< the description of its configuration struct
  std::vector<ReadOnlyRule> read_only;  ///< keys that cannot change while it runs
  std::string yaml_file;                ///< what a set with save rewrites; "" refuses saves
};

/// A copy of a component's configuration struct, type erased.
class ConfigValue {
 public:
  virtual ~ConfigValue() = default;
  /// A copy of this value.
  virtual std::unique_ptr<ConfigValue> clone() const = 0;
  /// The struct itself.
  virtual void* data() = 0;
  /// The struct itself.
  virtual const void* data() const = 0;
};

/// A ConfigValue of type T.
template <class T>
class TypedConfig : public ConfigValue {
 public:
  /// Holds a copy of value.
  explicit TypedConfig(const T& value) : value_(value) {}
  std::unique_ptr<ConfigValue> clone() const override {
    return std::make_unique<TypedConfig<T>>(value_);
  }
  void* data() override { return &value_; }
  const void* data() const override { return &value_; }

 private:
  T value_;
};

/// The component's side of a ParamServer, on the struct type T.
template <class T>
struct ParamHooks {
  /// The struct's own check beyond the table (may be null: the table's check only).
  std::function<core::ConfigCheck(const T&)> validate;
  /// Applies an accepted value at the component's clean point, before it returns; runs on
  /// a DDS thread and must not wait for another DDS callback (take the lock the scan
  /// callback holds). Required.
  std::function<void(const T&)> apply;
  /// Overwrites fields that change by other means (a navigator's method, rt/nav_select)
  /// in the running value before it is shown or copied (may be null).
  std::function<void(T*)> observe;
};

/// One node's parameter service; make it after the node's other readers and writers and
/// delete the dds::Node before it (the Node's reader calls into it).
class ParamServer {
 public:
  /// Starts serving initial (must pass the checks) with hooks; throws dds::DdsError.
  template <class T>
  ParamServer(dds::Node& node, ParamServerOptions options, const T& initial, ParamHooks<T> hooks,
              std::shared_ptr<spdlog::logger> log)
      : ParamServer(node, std::move(options), std::make_unique<TypedConfig<T>>(initial),
                    std::make_unique<TypedConfig<T>>(T{}), erase(std::move(hooks)),
                    std::move(log)) {}
  ParamServer(const ParamServer&) = delete;
  ParamServer& operator=(const ParamServer&) = delete;

  /// Answers one request (what the rt/param_request reader calls; public for tests).
  pasillo::msg::ParamReply handle(const pasillo::msg::ParamRequest& request);
  /// Changes applied since start.
  uint64_t changes_applied() const;

 private:
  struct ErasedHooks {
    std::function<core::ConfigCheck(const void*)> validate;
    std::function<void(const void*)> apply;
    std::function<void(void*)> observe;
  };
  template <class T>
  static ErasedHooks erase(ParamHooks<T> hooks) {
    ErasedHooks e;
    if (hooks.validate) {
      e.validate = [v = hooks.validate](const void* p) { return v(*static_cast<const T*>(p)); };
    }
    e.apply = [a = hooks.apply](const void* p) { a(*static_cast<const T*>(p)); };
    if (hooks.observe) e.observe = [o = hooks.observe](void* p) { o(static_cast<T*>(p)); };
    return e;
  }

  ParamServer(dds::Node& node, ParamServerOptions options, std::unique_ptr<ConfigValue> initial,
              std::unique_ptr<ConfigValue> defaults, ErasedHooks hooks,
              std::shared_ptr<spdlog::logger> log);
  pasillo::msg::ParamReply answer(const pasillo::msg::ParamRequest& request);
  void describe(const std::vector<std::string>& keys, pasillo::msg::ParamReply* reply);
  void set(const pasillo::msg::ParamRequest& request, pasillo::msg::ParamReply* reply);
  void publish_event(const pasillo::msg::ParamRequest& request, const std::vector<Change>& changes);
  bool save(std::string* error);

  ParamServerOptions options_;
  ErasedHooks hooks_;
  std::shared_ptr<spdlog::logger> log_;
  mutable std::mutex mutex_;
  std::unique_ptr<ConfigValue> running_;
  std::unique_ptr<ConfigValue> defaults_;
  std::map<std::string, pasillo::msg::ParamReply> last_reply_;  // per client: re-sends
  uint64_t applied_ = 0;
  dds::Writer<pasillo::msg::ParamReplyPubSubType>* reply_writer_ = nullptr;
  dds::Writer<pasillo::msg::ParamEventPubSubType>* event_writer_ = nullptr;
};

}  // namespace params
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_PARAMS_PARAM_SERVER_HPP
