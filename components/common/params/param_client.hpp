// ParamClient: asks one node for its parameters over DDS (rt/param_request, answers on
// rt/param_reply): list, describe, get, set (atomic). Used by `pasillo param` and meant
// for the viewer: it runs on the caller's participant, and besides the blocking calls
// (with a timeout) it has send() + reply() for a UI loop that must not wait.
#ifndef PASILLO_COMPONENTS_COMMON_PARAMS_PARAM_CLIENT_HPP
#define PASILLO_COMPONENTS_COMMON_PARAMS_PARAM_CLIENT_HPP

#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "components/common/dds/node.hpp"
#include "pasillo/msg/ParamReplyPubSubTypes.h"
#include "pasillo/msg/ParamRequestPubSubTypes.h"

namespace pasillo {
namespace params {

/// One request's answer: nullopt from the calls below means no reply in time.
using Reply = pasillo::msg::ParamReply;

/// A client of every node's ParamServer on one participant. Its reply reader lives as
/// long as the Node; what it fills is shared with it, so the client may go first.
class ParamClient {
 public:
  /// Makes the request writer and reply reader on node (which must outlive this);
  /// client names this client in requests and events (default "<name>-<pid>").
  explicit ParamClient(dds::Node& node, std::string client = "");
  ParamClient(const ParamClient&) = delete;
  ParamClient& operator=(const ParamClient&) = delete;

  /// Every parameter of node_name.
  std::optional<Reply> list(const std::string& node_name, double timeout_s);
  /// The named keys' descriptions and values.
  std::optional<Reply> get(const std::string& node_name, const std::vector<std::string>& keys,
                           double timeout_s);
  /// Sets every (key, text) at once, all or none; save: then into the node's YAML file.
  std::optional<Reply> set(const std::string& node_name,
                           const std::vector<std::pair<std::string, std::string>>& values,
                           bool save, double timeout_s);
  /// A whole request (op: ParamRequest_Constants::OP_*); blocks up to timeout_s [s],
  /// re-sending every 0.5 s until the node answers (a re-send is answered, not re-applied).
  std::optional<Reply> call(const std::string& node_name, uint8_t op,
                            const std::vector<std::string>& keys,
                            const std::vector<std::string>& values, bool save, double timeout_s);

  /// Non-blocking: sends a request once, returns its id (a UI re-sends with resend()).
  uint64_t send(const std::string& node_name, uint8_t op, const std::vector<std::string>& keys,
                const std::vector<std::string>& values, bool save);
  /// Writes the request of id again (no reply seen yet); false when id is unknown.
  bool resend(uint64_t id);
  /// The reply to id if it arrived (taken: a second call returns nullopt).
  std::optional<Reply> reply(uint64_t id);
  /// Readers of rt/param_request matched (ParamServers seen, at most one per node).
  int servers_matched() const;
  /// This client's name.
  const std::string& client() const { return state_->client; }

 private:
  // What the reply reader's callback fills (shared with it: it may outlive this client).
  struct State {
    std::string client;
    std::mutex mutex;
    std::condition_variable cv;
    uint64_t next_id = 0;
    std::map<uint64_t, pasillo::msg::ParamRequest> pending;
    std::map<uint64_t, Reply> replies;
  };
  std::shared_ptr<State> state_;
  dds::Writer<pasillo::msg::ParamRequestPubSubType>* writer_ = nullptr;
  dds::ReaderBase* reader_ = nullptr;
};

}  // namespace params
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_PARAMS_PARAM_CLIENT_HPP
