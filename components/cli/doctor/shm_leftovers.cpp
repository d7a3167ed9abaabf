// Shared-memory leftovers: the folder's Fast DDS files against what /proc says live
// processes map or hold open.
#include "components/cli/doctor/shm_leftovers.hpp"

#include <dirent.h>
#include <limits.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>

namespace pasillo {
namespace doctor {
namespace {

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The segment a file belongs to: "sem.fastrtps_port7400_mutex" and "fastrtps_port7400_el"
// belong to "fastrtps_port7400".
std::string group_of(std::string name) {
  if (starts_with(name, "sem.")) name = name.substr(4);
  for (const char* suffix : {"_mutex", "_el", "_sl"}) {
    if (ends_with(name, suffix)) {
      name.resize(name.size() - std::string(suffix).size());
      break;
    }
  }
  return name;
}

std::vector<std::string> list_dir(const std::string& dir) {
  std::vector<std::string> names;
  DIR* d = opendir(dir.c_str());
  if (d == nullptr) return names;
  while (const dirent* entry = readdir(d)) names.emplace_back(entry->d_name);
  closedir(d);
  return names;
}

// File names under `dir` that process `pid` maps or holds open; false when unreadable.
bool files_used_by(const std::string& pid, const std::string& dir, std::set<std::string>& used) {
  const std::string prefix = dir + "/";
  std::ifstream maps("/proc/" + pid + "/maps");
  if (!maps) return false;
  for (std::string line; std::getline(maps, line);) {
    const std::size_t at = line.find(prefix);
    if (at == std::string::npos) continue;
    std::string name = line.substr(at + prefix.size());
    const std::size_t deleted = name.find(" (deleted)");
    if (deleted != std::string::npos) name.resize(deleted);
    used.insert(name);
  }
  const std::string fd_dir = "/proc/" + pid + "/fd";
  for (const std::string& fd : list_dir(fd_dir)) {
    char target[PATH_MAX];
    const ssize_t n = ::readlink((fd_dir + "/" + fd).c_str(), target, sizeof(target) - 1);
    if (n <= 0) continue;
    const std::string path(target, static_cast<std::size_t>(n));
    if (starts_with(path, prefix)) used.insert(path.substr(prefix.size()));
  }
  return true;
}

}  // namespace

bool is_fastdds_shm_name(const std::string& name) {
  return starts_with(name, "fastrtps_") || starts_with(name, "sem.fastrtps_") ||
         starts_with(name, "fast_datasharing_") || starts_with(name, "sem.fast_datasharing_");
}

ShmScan scan_shm(const std::string& dir) {
  ShmScan scan;
  std::vector<std::string> files;
  for (const std::string& name : list_dir(dir)) {
    if (is_fastdds_shm_name(name)) files.push_back(name);
  }
  if (files.empty()) return scan;
  std::set<std::string> used;
  for (const std::string& pid : list_dir("/proc")) {
    if (pid.empty() || !std::all_of(pid.begin(), pid.end(), ::isdigit)) continue;
    if (!files_used_by(pid, dir, used) && ::access(("/proc/" + pid).c_str(), F_OK) == 0) {
      ++scan.unreadable;
    }
  }
  std::set<std::string> used_groups;
  for (const std::string& name : used) used_groups.insert(group_of(name));
  for (const std::string& name : files) {
    if (used.count(name) != 0 || used_groups.count(group_of(name)) != 0) {
      ++scan.in_use;
    } else {
      scan.unused.push_back(name);
    }
  }
  std::sort(scan.unused.begin(), scan.unused.end());
  return scan;
}

std::vector<std::string> remove_files(const std::string& dir,
                                      const std::vector<std::string>& names) {
  std::vector<std::string> failed;
  for (const std::string& name : names) {
    if (::unlink((dir + "/" + name).c_str()) != 0) failed.push_back(name);
  }
  return failed;
}

}  // namespace doctor
}  // namespace pasillo
