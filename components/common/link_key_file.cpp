// Link key file: permission check, size limit, hex parsing.
#include "components/common/link_key_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace pasillo {

namespace {
constexpr size_t kMaxKeyFileBytes = 256u;  // 64 digits and some whitespace
}  // namespace

bool load_link_key(const std::string& path, uint8_t key[core::link::kLinkKeySize],
                   std::string* error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    *error = path + ": cannot read the link key: " + std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    *error = path + ": the link key is not a regular file";
    return false;
  }
  if ((st.st_mode & S_IRWXO) != 0) {
    ::close(fd);
    char mode[8];
    std::snprintf(mode, sizeof(mode), "%04o", static_cast<unsigned>(st.st_mode & 07777));
    *error = path + ": the link key is accessible by others (mode " + mode + "); chmod 600 " + path;
    return false;
  }
  char text[kMaxKeyFileBytes + 1];
  size_t n = 0;
  for (;;) {
    const ssize_t r = ::read(fd, text + n, sizeof(text) - n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    n += static_cast<size_t>(r);
    if (n == sizeof(text)) break;
  }
  ::close(fd);
  const bool ok =
      n <= kMaxKeyFileBytes && core::link::parse_link_key_hex(text, n, key) == core::Status::kOk;
  volatile char* wipe = text;
  for (size_t i = 0; i < sizeof(text); ++i) wipe[i] = 0;
  if (!ok) {
    *error = path +
             ": expected the link key as 64 hex digits (32 random bytes), e.g. from "
             "'head -c 32 /dev/urandom | xxd -p -c 64'";
    return false;
  }
  return true;
}

}  // namespace pasillo
