// Reading the files to attach (see attached_files.hpp).
#include "components/cli/record/attached_files.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

namespace pasillo {
namespace cli {

std::string attachment_media_type(const std::string& name) {
  const std::string ext = std::filesystem::path(name).extension().string();
  if (ext == ".yaml" || ext == ".yml") return "application/yaml";
  if (ext == ".xml") return "application/xml";
  if (ext == ".json") return "application/json";
  if (ext == ".txt" || ext == ".env") return "text/plain";
  return "application/octet-stream";
}

bool read_attached_files(const std::vector<std::string>& specs, std::vector<AttachedFile>* out,
                         std::string* error) {
  std::set<std::string> names;
  for (const std::string& spec : specs) {
    AttachedFile file;
    const std::size_t eq = spec.find('=');
    file.path = eq == std::string::npos ? spec : spec.substr(eq + 1);
    file.name = eq == std::string::npos ? std::filesystem::path(spec).filename().string()
                                        : spec.substr(0, eq);
    if (file.name.empty() || file.path.empty()) {
      *error = "--attach " + spec + ": give PATH or NAME=PATH";
      return false;
    }
    if (!names.insert(file.name).second) {
      *error = "--attach " + spec + ": a second attachment named " + file.name;
      return false;
    }
    struct stat st {};
    if (::stat(file.path.c_str(), &st) != 0) {
      *error = "--attach " + file.path + ": " + std::strerror(errno);
      return false;
    }
    std::ifstream in(file.path, std::ios::binary);
    if (!S_ISREG(st.st_mode) || !in) {
      *error = "--attach " + file.path + ": not a readable file";
      return false;
    }
    file.data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    file.media_type = attachment_media_type(file.name);
    file.create_time_ns = static_cast<uint64_t>(st.st_mtim.tv_sec) * 1000000000ull +
                          static_cast<uint64_t>(st.st_mtim.tv_nsec);
    out->push_back(std::move(file));
  }
  return true;
}

}  // namespace cli
}  // namespace pasillo
