// The sensor end of a SCIP 2.0 session in virtual time, for in-process flights
// of the firmware's standalone mode: command bytes in, reply bytes out (QT,
// SCIP2.0, SS, VV, PP, BM, MS/MD streaming), scans supplied by the simulator
// with their 24-bit timestamps. Every baud rate is heard (no wire is modelled).
#ifndef PASILLO_SIM_URG_RESPONDER_HPP
#define PASILLO_SIM_URG_RESPONDER_HPP

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "core/scip/command.hpp"

namespace pasillo {
namespace sim {

/// A simulated URG-04LX's protocol end.
class UrgResponder {
 public:
  /// Bytes the host wrote to the sensor; each LF-terminated line is answered.
  void receive(const uint8_t* data, size_t n);
  /// True while an MS/MD stream runs (scans are wanted).
  bool streaming() const { return streaming_; }
  /// The streaming command's first and last step [step] (valid while streaming()).
  uint16_t start_step() const { return stream_.start_step; }
  uint16_t end_step() const { return stream_.end_step; }
  /// Queues one streamed scan reply of values (one per step of the stream) stamped
  /// timestamp_ms (low 24 bits); false (and nothing sent) when not streaming or the
  /// count does not match the stream's steps.
  bool put_scan(const std::vector<uint32_t>& values, uint32_t timestamp_ms);
  /// Moves up to capacity queued bytes into out [bytes].
  size_t read(uint8_t* out, size_t capacity);
  /// Command lines received, and those it could not parse (not answered).
  size_t commands() const { return commands_; }
  size_t bad_commands() const { return bad_commands_; }

 private:
  void answer(const std::string& line);
  void put(const uint8_t* data, size_t n);

  std::string line_;
  std::deque<uint8_t> out_;
  bool streaming_ = false;
  core::scip::Command stream_{};
  size_t commands_ = 0;
  size_t bad_commands_ = 0;
};

}  // namespace sim
}  // namespace pasillo

#endif  // PASILLO_SIM_URG_RESPONDER_HPP
