// A fake HAL for the firmware unit tests: a clock the test sets, SCI ports
// backed by byte queues, an ePWM that records every CMPA, a counting gate.
#ifndef PASILLO_TESTS_FIRMWARE_FAKE_HAL_HPP
#define PASILLO_TESTS_FIRMWARE_FAKE_HAL_HPP

#include <cstdint>
#include <deque>
#include <vector>

#include "firmware/hal/hal.hpp"

namespace pasillo {
namespace firmware {
namespace test {

class FakeClock : public hal::Clock {
 public:
  uint32_t now_us() override { return static_cast<uint32_t>(us & 0xFFFFFFFFu); }
  uint32_t now_ms() override { return static_cast<uint32_t>((us / 1000u) & 0xFFFFFFFFu); }
  void advance_ms(uint64_t ms) { us += ms * 1000u; }
  uint64_t us = 1000000u;  // starts at 1 s
};

class FakeSci : public hal::SciPort {
 public:
  size_t read(uint8_t* out, size_t capacity) override {
    size_t n = 0;
    while (n < capacity && !rx.empty()) {
      out[n++] = rx.front();
      rx.pop_front();
    }
    return n;
  }
  size_t write(const uint8_t* data, size_t n) override {
    const size_t take = n < write_limit ? n : write_limit;
    tx.insert(tx.end(), data, data + take);
    return take;
  }
  void inject(const std::vector<uint8_t>& bytes) {
    rx.insert(rx.end(), bytes.begin(), bytes.end());
  }
  std::vector<uint8_t> take_tx() {
    std::vector<uint8_t> out;
    out.swap(tx);
    return out;
  }
  bool set_baud(uint32_t rate) override {
    baud = rate;
    bauds.push_back(rate);
    return true;
  }
  std::deque<uint8_t> rx;
  std::vector<uint8_t> tx;
  uint32_t baud = 115200u;                       // current rate
  std::vector<uint32_t> bauds;                   // every set_baud()
  size_t write_limit = static_cast<size_t>(-1);  // bytes accepted per write() call
};

class FakePwm : public hal::Epwm {
 public:
  void configure(const hal::EpwmSetup& s) override {
    setup = s;
    configured = true;
    cmpa.push_back(s.cmpa);
  }
  void set_compare_a(uint16_t value) override { cmpa.push_back(value); }
  hal::EpwmSetup setup{};
  bool configured = false;
  std::vector<uint16_t> cmpa;  // every value written, the configure() one first
};

class CountingGate : public hal::Gate {
 public:
  uint32_t enter() override {
    ++depth;
    ++entries;
    if (depth > max_depth) max_depth = depth;
    return 7u;
  }
  void leave(uint32_t key) override {
    if (key != 7u) bad_keys++;
    --depth;
  }
  int depth = 0;
  int max_depth = 0;
  int entries = 0;
  int bad_keys = 0;
};

/// A complete fake HAL.
struct FakeBoard {
  FakeClock clock;
  FakeSci link;
  FakeSci laser;
  FakePwm pwm;
  CountingGate gate;
  hal::Hal hal() { return hal::Hal{&clock, &link, &laser, &pwm, &gate, nullptr, nullptr}; }
};

}  // namespace test
}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_TESTS_FIRMWARE_FAKE_HAL_HPP
