// Orphaned Fast DDS /dev/shm files: new since the launch began and unused.
#include "components/cli/launch/shm_cleanup.hpp"

#include <dirent.h>
#include <unistd.h>

#include <cctype>
#include <fstream>

namespace pasillo {
namespace launch {
namespace {

bool is_fastdds_file(const std::string& name) {
  return name.rfind("fastrtps_", 0) == 0 || name.rfind("sem.fastrtps_", 0) == 0 ||
         name.rfind("fastdds_", 0) == 0 || name.rfind("sem.fastdds_", 0) == 0;
}

std::set<std::string> list_dir(const std::string& dir) {
  std::set<std::string> names;
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return names;
  while (const dirent* entry = ::readdir(d)) names.insert(entry->d_name);
  ::closedir(d);
  return names;
}

// Paths every live process maps (/proc/*/maps) or holds open (/proc/*/fd).
std::set<std::string> paths_in_use() {
  std::set<std::string> used;
  for (const std::string& pid : list_dir("/proc")) {
    if (pid.empty() || !std::isdigit(static_cast<unsigned char>(pid[0]))) continue;
    std::ifstream maps("/proc/" + pid + "/maps");
    std::string line;
    while (std::getline(maps, line)) {
      const std::size_t slash = line.find('/');
      if (slash != std::string::npos) used.insert(line.substr(slash));
    }
    const std::string fd_dir = "/proc/" + pid + "/fd";
    for (const std::string& fd : list_dir(fd_dir)) {
      char target[512];
      const ssize_t n = ::readlink((fd_dir + "/" + fd).c_str(), target, sizeof(target) - 1);
      if (n > 0) used.insert(std::string(target, static_cast<std::size_t>(n)));
    }
  }
  return used;
}

}  // namespace

std::set<std::string> fastdds_shm_files(const std::string& dir) {
  std::set<std::string> files;
  for (const std::string& name : list_dir(dir)) {
    if (is_fastdds_file(name)) files.insert(name);
  }
  return files;
}

int remove_orphan_shm_files(const std::set<std::string>& before, const std::string& dir) {
  std::set<std::string> fresh;
  for (const std::string& name : fastdds_shm_files(dir)) {
    if (before.count(name) == 0) fresh.insert(name);
  }
  if (fresh.empty()) return 0;
  const std::set<std::string> used = paths_in_use();
  int removed = 0;
  for (const std::string& name : fresh) {
    const std::string path = dir + "/" + name;
    // A mapping reads "/dev/shm/name" (possibly " (deleted)"); skip any in use.
    const bool in_use = used.count(path) != 0 || used.count(path + " (deleted)") != 0;
    if (!in_use && ::unlink(path.c_str()) == 0) ++removed;
  }
  return removed;
}

}  // namespace launch
}  // namespace pasillo
