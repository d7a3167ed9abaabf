// Recording file names and free space (see recording_files.hpp).
#include "components/cli/record/recording_files.hpp"

#include <sys/stat.h>
#include <sys/statvfs.h>

namespace pasillo {
namespace cli {

namespace {

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

bool is_folder(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string default_name(std::time_t start) {
  std::tm tm{};
  localtime_r(&start, &tm);
  char buf[64];
  std::strftime(buf, sizeof(buf), "pasillo_%Y%m%d-%H%M%S", &tm);
  return buf;
}

}  // namespace

RecordingFiles::RecordingFiles(const std::string& output, bool split, std::time_t start)
    : split_(split) {
  std::string name = output;
  if (name.empty() || is_folder(name) || name.back() == '/') {
    folder_ = name.empty() ? "." : name;
    while (folder_.size() > 1 && folder_.back() == '/') folder_.pop_back();
    name = folder_ + "/" + default_name(start);
  } else {
    const std::size_t slash = name.rfind('/');
    folder_ = slash == std::string::npos ? "." : (slash == 0 ? "/" : name.substr(0, slash));
  }
  const std::string suffix = ".mcap";
  if (name.size() > suffix.size() &&
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
    name.resize(name.size() - suffix.size());
  }
  base_ = name;
  // A restarted recorder: a new name rather than a file of the previous run.
  for (int restart = 2; exists(candidate(1)) || exists(base_ + ".mcap"); ++restart) {
    base_ = name + "-" + std::to_string(restart);
  }
}

std::string RecordingFiles::candidate(int part) const {
  return split_ ? base_ + "_" + std::to_string(part) + ".mcap" : base_ + ".mcap";
}

std::string RecordingFiles::next() {
  do {
    ++part_;
  } while (exists(candidate(part_)) && split_);
  return candidate(part_);
}

double free_megabytes(const std::string& path) {
  struct statvfs vfs {};
  if (::statvfs(path.c_str(), &vfs) != 0) return -1.0;
  return static_cast<double>(vfs.f_bavail) * static_cast<double>(vfs.f_frsize) / (1024.0 * 1024.0);
}

}  // namespace cli
}  // namespace pasillo
