// Test side of pasillo-firmware-host's link: the pty master where a test
// writes ground frames and reads what the firmware sends, and the reader of
// the CSV PWM log.
#ifndef PASILLO_TESTS_FIRMWARE_HOST_PEER_HPP
#define PASILLO_TESTS_FIRMWARE_HOST_PEER_HPP

#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "components/common/serial/pseudo_terminal.hpp"
#include "link_frames.hpp"

namespace pasillo {
namespace firmware {
namespace test {

/// Unix time [s] with microseconds, as the PWM log writes it.
inline double unix_now_s() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

struct PwmRow {
  double t_s;
  long pulse_us;
};

/// Every row of the PWM log after its header.
inline std::vector<PwmRow> read_pwm_log(const std::string& path) {
  std::vector<PwmRow> rows;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line) || line != "t_s,pulse_us") return rows;
  while (std::getline(in, line)) {
    const std::size_t comma = line.find(',');
    if (comma == std::string::npos || line.back() == ',') break;  // a row being written
    rows.push_back(PwmRow{std::stod(line.substr(0, comma)), std::stol(line.substr(comma + 1))});
  }
  return rows;
}

/// The ground end of the link: a pty whose slave the firmware host opens.
class GroundPeer {
 public:
  bool open(std::string* error) { return pty_.open(115200, "", error); }
  const std::string& device() const { return pty_.client_path(); }
  void write(const std::vector<uint8_t>& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(pty_.master_fd(), bytes.data() + done, bytes.size() - done);
      if (n > 0)
        done += static_cast<std::size_t>(n);
      else
        usleep(1000);
    }
  }
  /// Reads what arrived and returns the messages decoded since the last call.
  std::vector<core::link::Message> read_messages() {
    std::vector<core::link::Message> out;
    uint8_t buf[1024];
    for (;;) {
      const ssize_t n = ::read(pty_.master_fd(), buf, sizeof(buf));
      if (n <= 0) break;
      for (ssize_t i = 0; i < n; ++i) {
        if (!parser_.feed(buf[i], 0)) continue;
        core::link::TransmitRequest r;
        if (core::link::decode_transmit_request(parser_.data(), parser_.size(), &r) !=
            core::Status::kOk) {
          ++non_request_frames;
          continue;
        }
        core::link::Message m;
        core::link::MessageReject why;
        if (core::link::decode_message(r.rf_data, r.rf_length, &m, &why) == core::Status::kOk) {
          out.push_back(m);
        } else {
          ++undecodable;
        }
      }
    }
    return out;
  }
  int non_request_frames = 0;
  int undecodable = 0;
  uint32_t frame_rejects() const { return parser_.stats().total_rejected(); }

 private:
  serial::PseudoTerminal pty_;
  core::link::FrameParser parser_;
};

}  // namespace test
}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_TESTS_FIRMWARE_HOST_PEER_HPP
