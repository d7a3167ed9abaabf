// ChaosControl: the harness's FIFO, read without blocking, one command a line.
#include "components/sim/chaos_control.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

namespace pasillo {
namespace simproc {

bool parse_chaos_line(const std::string& line, ChaosCommand* out) {
  std::istringstream in(line);
  std::string word, kind, rest;
  long long id = -1;
  double duration_ms = -1.0;
  if (!(in >> word >> id >> kind >> duration_ms) || word != "fault" || id < 0 ||
      id > 0xFFFFFFFFLL || !(duration_ms >= 0.0) || duration_ms > 600000.0 || (in >> rest)) {
    return false;
  }
  out->id = static_cast<uint32_t>(id);
  out->kind = kind;
  out->duration_s = duration_ms / 1000.0;
  return true;
}

ChaosControl::~ChaosControl() {
  if (fd_ >= 0) ::close(fd_);
}

bool ChaosControl::open(const std::string& path, std::string* error) {
  fd_ = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    *error = std::strerror(errno);
    return false;
  }
  return true;
}

std::vector<ChaosCommand> ChaosControl::take() {
  std::vector<ChaosCommand> commands;
  if (fd_ < 0) return commands;
  char buf[512];
  for (;;) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n <= 0) break;
    pending_.append(buf, static_cast<size_t>(n));
  }
  size_t eol;
  while ((eol = pending_.find('\n')) != std::string::npos) {
    ChaosCommand c;
    if (parse_chaos_line(pending_.substr(0, eol), &c)) commands.push_back(c);
    pending_.erase(0, eol + 1);
  }
  if (pending_.size() > 4096) pending_.clear();
  return commands;
}

}  // namespace simproc
}  // namespace pasillo
