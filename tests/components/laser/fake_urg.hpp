// An in-process URG-04LX behind a ByteLink, for deterministic unit tests of
// the SCIP session: core::scip::Responder answers (the one sensor end), and
// this fake adds the wire and the faults: it hears only at its own baud rate,
// can start in SCIP 1.1 or with a stream left running, swallows replies, goes
// silent or away, spoils a scan, and streams one scan per read when asked.
#ifndef PASILLO_TESTS_COMPONENTS_LASER_FAKE_URG_HPP
#define PASILLO_TESTS_COMPONENTS_LASER_FAKE_URG_HPP

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "components/laser/byte_link.hpp"
#include "core/scip/responder.hpp"

namespace pasillo {
namespace test {

class FakeUrg : public laser::ByteLink,
                private core::scip::ResponderPort,
                private core::scip::ResponderScanSource {
 public:
  uint32_t sensor_baud = 19200;  ///< the rate the sensor listens at; set before use [bit/s]
  bool scip11 = false;           ///< starts in SCIP 1.1 (answers SCIP2.0 in 1.1 form)
  bool streaming = false;        ///< a stream runs; set false: the sensor goes silent
  uint32_t time_ms = 1000;       ///< sensor clock [ms]
  std::vector<uint32_t> values = std::vector<uint32_t>(682, 1500);  ///< next scan's values
  bool corrupt_next = false;          ///< flip a data byte of the next scan
  bool lost = false;                  ///< the device is gone
  int drop_replies = 0;               ///< replies swallowed before answering again (line noise)
  std::vector<std::string> received;  ///< command lines received, in order

  bool write_all(const uint8_t* data, std::size_t n, std::string* error) override {
    if (lost) {
      *error = "fake: device lost";
      return false;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (data[i] != '\n') {
        line_ += static_cast<char>(data[i]);
        continue;
      }
      if (baud_ == sensor_baud) on_command(line_);
      line_.clear();
    }
    return true;
  }

  long read_some(uint8_t* data, std::size_t capacity, int timeout_ms, std::string* error) override {
    if (lost) {
      *error = "fake: device lost";
      return -1;
    }
    if (out_.empty() && streaming && baud_ == sensor_baud) {
      responder().revolve(time_ms);
      time_ms += 100;
    }
    if (out_.empty()) {  // nothing to say: behave like a quiet line
      std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms < 5 ? timeout_ms : 5));
      return 0;
    }
    std::size_t n = 0;
    while (n < capacity && !out_.empty()) {
      data[n++] = out_.front();
      out_.pop_front();
    }
    return static_cast<long>(n);
  }

  /// Leaves an MS0044072500000 stream running, as a previous session would.
  void leave_stream_running() {
    answer("MS0044072500000");
    out_.clear();  // that session read the 00 reply
  }

  bool set_baud(uint32_t baud, std::string*) override {
    baud_ = baud;
    return true;
  }
  void discard_input() override { out_.clear(); }
  uint32_t host_baud() const { return baud_; }

 private:
  // The responder, made at first use at the rate the test set.
  core::scip::Responder& responder() {
    if (!responder_) {
      core::scip::ResponderConfig c;
      c.power_on_baud = sensor_baud;
      c.scan_period_ms = 0u;  // one scan per read_some() while streaming
      c.firmware = "1.0";
      c.serial = "F0000001";
      responder_.reset(new core::scip::Responder(c, *this, *this));
    }
    return *responder_;
  }
  void answer(const std::string& line) {
    const std::string l = line + "\n";
    responder().receive(reinterpret_cast<const uint8_t*>(l.data()), l.size(), time_ms);
    sensor_baud = responder().baud();
    streaming = responder().streaming();
  }
  void on_command(const std::string& line) {
    received.push_back(line);
    if (drop_replies > 0 && line != "QT" && line != "SCIP2.0") {
      --drop_replies;
      return;
    }
    if (scip11) {
      // SCIP 1.1 answers: echo, one status character, LF LF.
      if (line == "SCIP2.0") scip11 = false;
      const std::string r = line + "\n0\n\n";
      out_.insert(out_.end(), r.begin(), r.end());
      return;
    }
    answer(line);
  }
  void write(const uint8_t* reply, std::size_t n, const core::scip::ReplyInfo& info) override {
    std::vector<uint8_t> b(reply, reply + n);
    if (info.scan && corrupt_next) {
      b[b.size() / 2] = static_cast<uint8_t>(b[b.size() / 2] == '0' ? '1' : '0');
      corrupt_next = false;
    }
    out_.insert(out_.end(), b.begin(), b.end());
  }
  void set_baud(uint32_t) override {}  // sensor_baud follows responder().baud()
  bool next_scan(uint32_t* raw, std::size_t count) override {
    if (values.size() != count) return false;
    std::copy(values.begin(), values.end(), raw);
    return true;
  }

  uint32_t baud_ = 0;
  std::string line_;
  std::deque<uint8_t> out_;
  std::unique_ptr<core::scip::Responder> responder_;
};

}  // namespace test
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_LASER_FAKE_URG_HPP
