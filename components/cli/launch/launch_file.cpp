// Launch file parsing and ${...} expansion; every error names the file and line.
#include "components/cli/launch/launch_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <set>

#include "components/common/yaml_section.hpp"

namespace pasillo {
namespace launch {
namespace {

using config::yaml_where;

[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& what) {
  throw LaunchError(yaml_where(file, node) + ": " + what);
}

std::string scalar(const std::string& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) fail(file, node, "'" + key + "' must be a single value");
  return node.as<std::string>();
}

double number(const std::string& file, const YAML::Node& node, const std::string& key, double lo,
              double hi) {
  const std::string text = scalar(file, node, key);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(value >= lo && value <= hi)) {
    fail(file, node,
         "'" + key + "' must be a number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
             "], got '" + text + "'");
  }
  return value;
}

bool boolean(const std::string& file, const YAML::Node& node, const std::string& key) {
  const std::string text = scalar(file, node, key);
  if (text == "true") return true;
  if (text == "false") return false;
  fail(file, node, "'" + key + "' must be true or false, got '" + text + "'");
}

void reject_unknown_keys(const std::string& file, const YAML::Node& map,
                         const std::set<std::string>& known, const std::string& what) {
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>();
    if (known.count(key) == 0) fail(file, entry.first, "unknown key '" + key + "' in " + what);
  }
}

RestartPolicy restart_policy(const std::string& file, const YAML::Node& node,
                             const std::map<std::string, std::string>& vars) {
  const std::string text = expand(scalar(file, node, "restart"), vars, yaml_where(file, node));
  if (text == "never") return RestartPolicy::kNever;
  if (text == "on-failure") return RestartPolicy::kOnFailure;
  if (text == "always") return RestartPolicy::kAlways;
  fail(file, node, "'restart' must be never, on-failure or always, got '" + text + "'");
}

ProcessSpec load_process(const std::string& file, const YAML::Node& node,
                         const std::map<std::string, std::string>& vars,
                         const std::map<std::string, std::string>& common_env) {
  if (!node.IsMap()) fail(file, node, "each entry of 'processes' must be a map");
  reject_unknown_keys(
      file, node,
      {"name", "cmd", "env", "restart", "required", "ready", "stop_timeout_s", "max_restarts"},
      "a process");
  ProcessSpec spec;
  if (!node["name"]) fail(file, node, "a process needs a 'name'");
  spec.name = scalar(file, node["name"], "name");
  if (spec.name.empty()) fail(file, node["name"], "'name' must not be empty");
  const YAML::Node cmd = node["cmd"];
  if (!cmd || !cmd.IsSequence() || cmd.size() == 0) {
    fail(file, cmd ? cmd : node, "process '" + spec.name + "' needs 'cmd': a non-empty list");
  }
  for (const YAML::Node& word : cmd) {
    spec.argv.push_back(expand(scalar(file, word, "cmd"), vars, yaml_where(file, word)));
  }
  spec.env = common_env;
  if (const YAML::Node env = node["env"]) {
    if (!env.IsMap()) fail(file, env, "'env' must be a map of NAME: value");
    for (const auto& entry : env) {
      spec.env[entry.first.as<std::string>()] =
          expand(scalar(file, entry.second, "env"), vars, yaml_where(file, entry.second));
    }
  }
  if (node["restart"]) spec.restart = restart_policy(file, node["restart"], vars);
  if (node["required"]) spec.required = boolean(file, node["required"], "required");
  if (const YAML::Node ready = node["ready"]) {
    if (!ready.IsMap()) fail(file, ready, "'ready' must be a map {path, timeout_s}");
    reject_unknown_keys(file, ready, {"path", "timeout_s"}, "'ready'");
    if (!ready["path"]) fail(file, ready, "'ready' needs a 'path'");
    spec.ready_path =
        expand(scalar(file, ready["path"], "path"), vars, yaml_where(file, ready["path"]));
    if (ready["timeout_s"]) {
      spec.ready_timeout_s = number(file, ready["timeout_s"], "timeout_s", 0.1, 600.0);
    }
  }
  if (node["stop_timeout_s"]) {
    spec.stop_timeout_s = number(file, node["stop_timeout_s"], "stop_timeout_s", 0.1, 120.0);
  }
  if (node["max_restarts"]) {
    spec.max_restarts =
        static_cast<int>(number(file, node["max_restarts"], "max_restarts", -1, 1e6));
  }
  return spec;
}

}  // namespace

std::string expand(const std::string& text, const std::map<std::string, std::string>& vars,
                   const std::string& at) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] != '$' || i + 1 >= text.size() || text[i + 1] != '{') {
      out += text[i++];
      continue;
    }
    // The matching '}' (a default may hold ${...} of its own).
    std::size_t close = i + 2;
    for (int depth = 1; close < text.size(); ++close) {
      if (text[close] == '{') ++depth;
      if (text[close] == '}' && --depth == 0) break;
    }
    if (close >= text.size()) throw LaunchError(at + ": unterminated '${' in '" + text + "'");
    std::string name = text.substr(i + 2, close - i - 2);
    std::string fallback;
    bool has_fallback = false;
    const std::size_t dash = name.find(":-");
    if (dash != std::string::npos) {
      fallback = name.substr(dash + 2);
      name = name.substr(0, dash);
      has_fallback = true;
    }
    if (name.empty()) throw LaunchError(at + ": empty '${}' in '" + text + "'");
    const auto var = vars.find(name);
    const char* env = std::getenv(name.c_str());
    if (var != vars.end()) {
      out += var->second;
    } else if (env != nullptr && *env != '\0') {
      out += env;
    } else if (has_fallback) {
      out += expand(fallback, vars, at);
    } else {
      throw LaunchError(at + ": '${" + name +
                        "}' is not a launch argument or an environment variable");
    }
    i = close + 1;
  }
  return out;
}

namespace {

LaunchFile load(const std::string& path, const std::vector<std::string>& overrides,
                const std::string& run_dir) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw LaunchError(path + ": cannot read the launch file");
  } catch (const YAML::ParserException& e) {
    throw LaunchError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw LaunchError(path + ": a launch file is a map with 'processes'");
  reject_unknown_keys(path, root, {"args", "env", "processes"}, "the launch file");

  LaunchFile launch;
  launch.path = path;
  std::map<std::string, std::string> vars;
  const std::size_t slash = path.find_last_of('/');
  vars["launch_dir"] = slash == std::string::npos ? "." : path.substr(0, slash);
  vars["run_dir"] = run_dir;
  // Arguments are expanded in file order, so later ones may use earlier ones.
  std::map<std::string, std::string> given;
  for (const std::string& item : overrides) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw LaunchError("--arg '" + item + "': expected name=value");
    }
    given[item.substr(0, eq)] = item.substr(eq + 1);
  }
  if (const YAML::Node args = root["args"]) {
    if (!args.IsMap()) fail(path, args, "'args' must be a map of name: default");
    for (const auto& entry : args) {
      const std::string name = entry.first.as<std::string>();
      if (name == "run_dir" || name == "launch_dir")
        fail(path, entry.first, "'" + name + "' is built in");
      const auto over = given.find(name);
      vars[name] = over != given.end() ? over->second
                                       : expand(scalar(path, entry.second, name), vars,
                                                yaml_where(path, entry.second));
      launch.args[name] = vars[name];
      if (over != given.end()) given.erase(over);
    }
  }
  if (!given.empty()) {
    throw LaunchError("--arg '" + given.begin()->first + "': " + path +
                      " declares no such argument");
  }
  std::map<std::string, std::string> common_env;
  if (const YAML::Node env = root["env"]) {
    if (!env.IsMap()) fail(path, env, "'env' must be a map of NAME: value");
    for (const auto& entry : env) {
      common_env[entry.first.as<std::string>()] =
          expand(scalar(path, entry.second, "env"), vars, yaml_where(path, entry.second));
    }
  }
  const YAML::Node processes = root["processes"];
  if (!processes || !processes.IsSequence() || processes.size() == 0) {
    fail(path, processes ? processes : root, "'processes' must be a non-empty list");
  }
  std::set<std::string> names;
  for (const YAML::Node& node : processes) {
    ProcessSpec spec = load_process(path, node, vars, common_env);
    if (!names.insert(spec.name).second)
      fail(path, node["name"], "duplicate process name '" + spec.name + "'");
    launch.processes.push_back(std::move(spec));
  }
  return launch;
}

}  // namespace

LaunchFile load_launch_file(const std::string& path, const std::vector<std::string>& overrides,
                            const std::string& run_dir) {
  try {
    return load(path, overrides, run_dir);
  } catch (const YAML::Exception& e) {  // a key that is not a scalar, and the like
    throw LaunchError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

}  // namespace launch
}  // namespace pasillo
