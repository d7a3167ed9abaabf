// SigningStateFile: read, reserve ahead, atomic rewrite.
#include "gateway/signing_state_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <utility>

#include "core/link/message_signing.hpp"

namespace pasillo {
namespace gateway {

SigningStateFile::SigningStateFile(std::string path, uint64_t reserve)
    : path_(std::move(path)), reserve_(reserve) {}

bool SigningStateFile::open(uint64_t clock, uint64_t* resume_after, std::string* error) {
  uint64_t stored = 0;
  std::ifstream in(path_);
  if (in) {
    std::string text;
    std::getline(in, text);
    errno = 0;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    if (text.empty() || text[0] == '-' || errno != 0 || *end != '\0' ||
        v > core::link::kMaxSignatureTimestamp) {
      *error = path_ + ": not a signing state file (expected one decimal timestamp)";
      return false;
    }
    stored = v;
  } else if (errno != ENOENT) {
    *error = path_ + ": cannot read the signing state: " + std::strerror(errno);
    return false;
  }
  *resume_after = stored;
  const uint64_t base = stored > clock ? stored : clock;
  return store(base + reserve_, error);
}

bool SigningStateFile::keep(uint64_t last_sent, std::string* error) {
  if (last_sent + reserve_ / 2u < reserved_) return true;
  return store(last_sent + reserve_, error);
}

bool SigningStateFile::store(uint64_t value, std::string* error) {
  const std::string tmp = path_ + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) {
    *error = tmp + ": cannot write the signing state: " + std::strerror(errno);
    return false;
  }
  char line[32];
  const int n = std::snprintf(line, sizeof(line), "%llu\n", static_cast<unsigned long long>(value));
  const bool written = n > 0 && ::write(fd, line, static_cast<size_t>(n)) == n && ::fsync(fd) == 0;
  ::close(fd);
  if (!written || std::rename(tmp.c_str(), path_.c_str()) != 0) {
    *error = path_ + ": cannot write the signing state: " + std::strerror(errno);
    ::unlink(tmp.c_str());
    return false;
  }
  reserved_ = value;
  return true;
}

}  // namespace gateway
}  // namespace pasillo
