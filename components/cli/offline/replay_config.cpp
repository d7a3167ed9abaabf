// Picking the replay's navigator configuration (see replay_config.hpp).
#include "components/cli/offline/replay_config.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "components/common/config/config.hpp"
#include "components/common/mcap/reader.hpp"

namespace pasillo {
namespace cli {
namespace {

// The navigator's own loader reads files: the recorded text goes through a scratch file.
bool load_yaml_text(const std::string& text, const std::string& name, core::NavigatorConfig* out,
                    std::string* error) {
  char path[] = "/tmp/pasillo-replay-config-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) {
    *error = name + ": cannot make a scratch file for it";
    return false;
  }
  close(fd);
  std::ofstream(path) << text;
  bool ok = true;
  try {
    *out = config::load_navigator_config(path);
  } catch (const config::ConfigError& e) {
    *error = name + ": " + e.what();
    ok = false;
  }
  std::remove(path);
  return ok;
}

// The attachment's name without .yaml/.yml, or "" when it is not YAML.
std::string yaml_stem(const std::string& name) {
  const std::filesystem::path p(name);
  const std::string ext = p.extension().string();
  return ext == ".yaml" || ext == ".yml" ? p.stem().string() : std::string();
}

bool named_for(const std::string& stem, const std::string& source) {
  if (source.empty()) return false;
  if (stem == source) return true;
  for (const char* sep : {"-", "_", "@", "."}) {
    if (stem == "navigator" + std::string(sep) + source) return true;
  }
  return false;
}

std::string joined(const std::vector<mcap::AttachmentIndex>& list) {
  std::string out;
  for (const mcap::AttachmentIndex& a : list) out += (out.empty() ? "" : ", ") + a.name;
  return out;
}

}  // namespace

bool is_navigator_attachment(const std::string& name, const std::string& source) {
  const std::string stem = yaml_stem(name);
  if (stem.empty()) return false;
  return stem.rfind("navigator", 0) == 0 || named_for(stem, source);
}

std::optional<RecordedYaml> recorded_navigator_yaml(const Recording& recording,
                                                    const std::string& source, std::string* error) {
  mcap::McapReader reader;
  if (!reader.open(recording.path())) return std::nullopt;  // Recording read it: no attachments
  std::vector<mcap::AttachmentIndex> navigators;
  std::vector<mcap::AttachmentIndex> for_source;
  for (const mcap::AttachmentIndex& a : reader.attachment_indexes()) {
    if (!is_navigator_attachment(a.name, source)) continue;
    navigators.push_back(a);
    if (named_for(yaml_stem(a.name), source)) for_source.push_back(a);
  }
  const mcap::AttachmentIndex* chosen = nullptr;
  if (for_source.size() == 1) {
    chosen = &for_source.front();
  } else if (navigators.size() == 1) {
    chosen = &navigators.front();
  } else if (navigators.empty()) {
    return std::nullopt;
  } else {
    *error = recording.path() + ": several navigator configurations recorded (" +
             joined(navigators) + "), none named for --source " + source +
             ": give the one to use with --config";
    return std::nullopt;
  }
  mcap::Attachment attachment;
  if (!reader.read_attachment(*chosen, attachment)) {
    *error = recording.path() + ": recorded navigator configuration " + chosen->name + ": " +
             reader.error() + " (give one with --config)";
    return std::nullopt;
  }
  return RecordedYaml{chosen->name, std::string(attachment.data.begin(), attachment.data.end())};
}

bool choose_replay_config(const std::string& config_path, const Recording& recording,
                          const std::string& source, ReplayConfig* out, std::string* error) {
  if (!config_path.empty()) {
    try {
      out->config = config::load_navigator_config(config_path);
    } catch (const config::ConfigError& e) {
      *error = std::string("--config: ") + e.what();
      return false;
    }
    out->origin = config_path;
    return true;
  }
  const std::optional<RecordedYaml> yaml = recorded_navigator_yaml(recording, source, error);
  if (yaml) {
    out->origin = "recorded with the flight (attachment " + yaml->name + ")";
    return load_yaml_text(yaml->text, recording.path() + ": recorded " + yaml->name, &out->config,
                          error);
  }
  if (!error->empty()) return false;
  out->config = core::NavigatorConfig();
  out->origin = "built-in defaults (no --config, and the recording carries none)";
  return true;
}

}  // namespace cli
}  // namespace pasillo
