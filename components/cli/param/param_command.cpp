// `pasillo param`: one request to one node through ParamClient, its reply printed as
// text or JSON (see param_command.hpp).
#include "components/cli/param/param_command.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

#include "components/cli/live/live_dds.hpp"
#include "components/cli/live/topic_json.hpp"
#include "components/common/params/param_client.hpp"
#include "components/common/params/yaml_values.hpp"

namespace pasillo {
namespace cli {
namespace {

namespace op = pasillo::msg::ParamRequest_Constants;
using Reply = pasillo::msg::ParamReply;
using Description = pasillo::msg::ParamDescription;

CLI::App* action(CLI::App* param, const char* name, const char* help, ParamOptions* o) {
  CLI::App* cmd = param->add_subcommand(name, help);
  cmd->add_option("NODE", o->node, "node name: a navigator's --id, filter, ...")->required();
  cmd->callback([o, name] { o->action = name; });
  return cmd;
}

// "a.b.c: value" lines, or a YAML mapping nested by key path (dump).
std::string yaml_of(const std::vector<Description>& params) {
  std::string out;
  std::vector<std::string> open;  // the sections written so far, outermost first
  for (const Description& d : params) {
    if (d.type() == "text") continue;  // the loader's own keys: not served
    std::vector<std::string> parts;
    std::stringstream key(d.key());
    for (std::string part; std::getline(key, part, '.');) parts.push_back(part);
    std::size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common]) {
      ++common;
    }
    open.resize(common);
    for (std::size_t i = common; i + 1 < parts.size(); ++i) {
      out += std::string(2 * i, ' ') + parts[i] + ":\n";
      open.push_back(parts[i]);
    }
    out += std::string(2 * (parts.size() - 1), ' ') + parts.back() + ": " + d.value() + "\n";
  }
  return out;
}

void print_table(const std::vector<Description>& params) {
  std::size_t key_w = 3;
  std::size_t value_w = 5;
  for (const Description& d : params) {
    key_w = std::max(key_w, d.key().size());
    value_w = std::max(value_w, d.value().size());
  }
  std::printf("%-*s  %-*s  %-6s  %s\n", static_cast<int>(key_w), "key", static_cast<int>(value_w),
              "value", "unit", "range");
  for (const Description& d : params) {
    std::printf("%-*s  %-*s  %-6s  %s%s\n", static_cast<int>(key_w), d.key().c_str(),
                static_cast<int>(value_w), d.value().c_str(), d.unit().c_str(), d.range().c_str(),
                d.read_only() ? "  (read only)" : "");
  }
}

void print_description(const Description& d) {
  std::printf(
      "%s\n  type: %s\n  unit: %s\n  range: %s\n  default: %s\n  value: %s\n"
      "  read only: %s\n  doc: %s\n",
      d.key().c_str(), d.type().c_str(), d.unit().empty() ? "-" : d.unit().c_str(),
      d.range().c_str(), d.default_value().c_str(), d.value().c_str(), d.read_only() ? "yes" : "no",
      d.doc().c_str());
}

int print_reply(const ParamOptions& o, const Reply& reply) {
  const bool json = o.format == "json";
  if (!reply.accepted()) {
    if (json) std::printf("%s\n", to_json(reply, NonFinite::kNull).dump().c_str());
    std::string line = reply.reason();
    for (char& c : line) c = c == '\n' ? ' ' : c;
    std::fprintf(stderr, "pasillo: %s refused: %s\n", o.node.c_str(), line.c_str());
    return kExitNotDone;
  }
  if (json) {
    if (o.action == "get" || o.action == "dump") {
      nlohmann::ordered_json values = nlohmann::ordered_json::object();
      for (const Description& d : reply.params()) values[d.key()] = d.value();
      std::printf("%s\n", values.dump().c_str());
    } else {
      std::printf("%s\n", to_json(reply, NonFinite::kNull).dump().c_str());
    }
    return 0;
  }
  if (o.action == "list") {
    print_table(reply.params());
  } else if (o.action == "describe") {
    for (const Description& d : reply.params()) print_description(d);
  } else if (o.action == "dump") {
    std::printf("%s", yaml_of(reply.params()).c_str());
  } else if (o.action == "get") {
    for (const Description& d : reply.params()) {
      std::printf("%s: %s\n", d.key().c_str(), d.value().c_str());
    }
  } else {  // set, load
    std::printf("%s: accepted%s%s\n", o.node.c_str(), reply.reason().empty() ? "" : " (",
                reply.reason().empty() ? "" : (reply.reason() + ")").c_str());
    for (const Description& d : reply.params()) {
      std::printf("%s: %s\n", d.key().c_str(), d.value().c_str());
    }
  }
  return 0;
}

// The (key, value) pairs of a set's KEY=VALUE arguments or a load's file.
std::optional<std::vector<std::pair<std::string, std::string>>> assignments(const ParamOptions& o) {
  std::vector<std::pair<std::string, std::string>> out;
  if (o.action == "load") {
    if (o.args.size() != 1) {
      fail("param load: give one YAML file", kExitBadInput);
      return std::nullopt;
    }
    std::ifstream in(o.args[0]);
    if (!in) {
      fail("param load: cannot read " + o.args[0], kExitBadInput);
      return std::nullopt;
    }
    std::stringstream text;
    text << in.rdbuf();
    try {
      out = params::flatten_yaml(text.str());
    } catch (const std::exception& e) {
      fail(o.args[0] + ": " + e.what(), kExitBadInput);
      return std::nullopt;
    }
    return out;
  }
  for (const std::string& a : o.args) {
    const std::size_t eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      fail("param set: '" + a + "' is not KEY=VALUE", kExitBadInput);
      return std::nullopt;
    }
    out.emplace_back(a.substr(0, eq), a.substr(eq + 1));
  }
  if (out.empty() && !o.save) {
    fail("param set: give KEY=VALUE (or --save alone)", kExitBadInput);
    return std::nullopt;
  }
  return out;
}

}  // namespace

CLI::App* add_param_command(CLI::App& app, ParamOptions* o) {
  CLI::App* param = app.add_subcommand("param", "a running node's parameters over DDS");
  param->require_subcommand(1);
  param->fallthrough();
  param->add_option("--format", o->format, "text (default) or json")
      ->check(CLI::IsMember({"text", "json"}));
  param->add_option("--timeout", o->timeout_s, "[s] wait for the node's reply (default 5)")
      ->check(CLI::Range(0.1, 600.0));
  action(param, "list", "every parameter with its value, unit and range", o);
  action(param, "describe", "the named keys in full (type, range, default, doc)", o)
      ->add_option("KEY", o->args, "key paths")
      ->required();
  action(param, "get", "the named keys' values", o)
      ->add_option("KEY", o->args, "key paths")
      ->required();
  CLI::App* set = action(param, "set", "set KEY=VALUE... at once: all or none", o);
  set->add_option("KEY=VALUE", o->args, "assignments");
  set->add_flag("--save", o->save, "then write the running values into the node's YAML file");
  action(param, "dump", "the running values as YAML", o);
  CLI::App* load = action(param, "load", "set every value of a YAML file at once", o);
  load->add_option("FILE", o->args, "YAML file (dump's form)")->required();
  load->add_flag("--save", o->save, "then write the running values into the node's YAML file");
  return param;
}

int run_param(const ParamOptions& o) {
  if (o.node.empty()) return fail("param: the node name is empty", kExitBadInput);
  std::vector<std::pair<std::string, std::string>> values;
  if (o.action == "set" || o.action == "load") {
    const auto parsed = assignments(o);
    if (!parsed) return kExitBadInput;
    values = *parsed;
  }
  route_fastdds_log_to_stderr();
  return run_guarded([&]() -> int {
    dds::Node node(node_options(o.dds, "pasillo-param"));
    params::ParamClient client(node, "pasillo-param-" + std::to_string(::getpid()));
    std::optional<Reply> reply;
    if (o.action == "list" || o.action == "dump") {
      reply = client.list(o.node, o.timeout_s);
    } else if (o.action == "describe") {
      reply = client.call(o.node, op::OP_DESCRIBE, o.args, {}, false, o.timeout_s);
    } else if (o.action == "get") {
      reply = client.get(o.node, o.args, o.timeout_s);
    } else {
      reply = client.set(o.node, values, o.save, o.timeout_s);
    }
    if (!reply) {
      return fail("no reply from node '" + o.node + "' in " + seconds_text(o.timeout_s) +
                      " s (is it running, on this domain, under this name?)",
                  kExitNoReply);
    }
    return print_reply(o, *reply);
  });
}

}  // namespace cli
}  // namespace pasillo
