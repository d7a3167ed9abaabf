// Following the external firmware's pulse reports (see external_firmware.hpp).
#include "components/sim/external_firmware.hpp"

#include <cstdlib>

namespace pasillo {
namespace simproc {

namespace {
// The number after " key=" in line, or -1.
long field(const std::string& line, const char* key) {
  const std::string k = std::string(" ") + key + "=";
  const size_t at = line.find(k);
  return at == std::string::npos ? -1 : std::strtol(line.c_str() + at + k.size(), nullptr, 10);
}
}  // namespace

ExternalFirmwarePulse::~ExternalFirmwarePulse() {
  if (file_ != nullptr) std::fclose(file_);
}

void ExternalFirmwarePulse::poll() {
  if (file_ == nullptr) {
    file_ = std::fopen(path_.c_str(), "r");
    if (file_ == nullptr) return;
  }
  char buf[4096];
  for (;;) {
    const size_t n = std::fread(buf, 1, sizeof buf, file_);
    if (n == 0) break;
    partial_.append(buf, n);
  }
  std::clearerr(file_);  // at the end for now: the next poll reads what was appended
  size_t start = 0;
  for (size_t nl = partial_.find('\n'); nl != std::string::npos; nl = partial_.find('\n', start)) {
    parse(partial_.substr(start, nl - start));
    start = nl + 1;
  }
  partial_.erase(0, start);
}

void ExternalFirmwarePulse::parse(const std::string& line) {
  if (line.compare(0, 4, "pwm ") != 0) return;
  const long pulse = field(line, "pulse_us");
  const long failsafe = field(line, "failsafe");
  if (pulse <= 0 || pulse > 65535 || failsafe < 0) return;
  pulse_us_ = static_cast<uint16_t>(pulse);
  failsafe_ = failsafe != 0;
  const long trips = field(line, "trips");
  if (trips >= 0) trips_ = static_cast<uint32_t>(trips);
  ++reports_;
}

}  // namespace simproc
}  // namespace pasillo
