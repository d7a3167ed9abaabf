// The firmware's hardware abstraction: a clock, non-blocking SCI ports, the
// yaw ePWM, a gate for the protected servers and wake-up semaphores for the
// tasks. The F28335 port implements it on registers and SYS/BIOS, the host
// port on serial devices, a simulator with its own vehicle model.
#ifndef PASILLO_FIRMWARE_HAL_HAL_HPP
#define PASILLO_FIRMWARE_HAL_HAL_HPP

#include <stddef.h>
#include <stdint.h>

namespace pasillo {
namespace firmware {
namespace hal {

/// Free-running microsecond clock; wraps every 2^32 us (~71.6 min).
class Clock {
 public:
  /// Time since an arbitrary origin [us].
  virtual uint32_t now_us() = 0;
  /// Time since the same origin [ms] (wraps every 2^32 ms in a port that counts ms).
  virtual uint32_t now_ms() = 0;

 protected:
  ~Clock() {}
};

/// One SCI (UART) port; both calls never block.
class SciPort {
 public:
  /// Copies up to `capacity` received bytes into `out`; returns how many [bytes].
  virtual size_t read(uint8_t* out, size_t capacity) = 0;
  /// Queues up to `n` bytes for transmission; returns how many were taken [bytes].
  virtual size_t write(const uint8_t* data, size_t n) = 0;
  /// Changes the bit rate after the queued bytes have left [bit/s]; false when the
  /// port cannot (the default: a port without rates, e.g. an in-process link).
  virtual bool set_baud(uint32_t baud) {
    (void)baud;
    return false;
  }

 protected:
  ~SciPort() {}
};

/// ePWM time-base and action set-up: up-count mode, output A high at zero and
/// low at CMPA (so the pulse lasts CMPA time-base ticks).
struct EpwmSetup {
  uint16_t tbprd;          ///< TBPRD: period is TBPRD + 1 ticks [ticks]
  uint8_t hspclkdiv_code;  ///< TBCTL.HSPCLKDIV field (0..7 -> /1,/2,/4,...,/14)
  uint8_t clkdiv_code;     ///< TBCTL.CLKDIV field (0..7 -> /1,/2,/4,...,/128)
  uint16_t cmpa;           ///< initial CMPA [ticks]
  uint32_t tbclk_hz;       ///< resulting time-base clock, SYSCLKOUT / divisor [Hz]
};

/// The yaw channel's ePWM module.
class Epwm {
 public:
  /// Programs period and prescaler (once, at start).
  virtual void configure(const EpwmSetup& setup) = 0;
  /// Sets CMPA (shadowed: takes effect at the next period) [ticks].
  virtual void set_compare_a(uint16_t cmpa) = 0;

 protected:
  ~Epwm() {}
};

/// Mutual exclusion for the protected servers (SYS/BIOS GateMutexPri, or a
/// no-op on a single-threaded host). enter() returns a key for leave().
class Gate {
 public:
  virtual uint32_t enter() = 0;
  virtual void leave(uint32_t key) = 0;

 protected:
  ~Gate() {}
};

/// Wakes a task (SYS/BIOS Semaphore_post). Tasks find their work in the
/// servers, so a port that polls every task may leave these null.
class Semaphore {
 public:
  virtual void post() = 0;

 protected:
  ~Semaphore() {}
};

/// Everything the app touches. `laser` may be null in companion mode; `gate`
/// and the semaphores may be null (no locking, no wake-ups).
struct Hal {
  Clock* clock;                ///< required
  SciPort* link;               ///< XBee / direct UART to the gateway; required
  SciPort* laser;              ///< URG-04LX (standalone mode)
  Epwm* yaw_pwm;               ///< yaw pulse to the autopilot; required
  Gate* gate;                  ///< protects the servers
  Semaphore* decode_wake;      ///< posted when a scan frame has been received
  Semaphore* navigation_wake;  ///< posted when a filtered scan is ready
};

/// RAII helper: enters a gate (if any) for the scope.
class GateLock {
 public:
  explicit GateLock(Gate* gate) : gate_(gate), key_(gate != 0 ? gate->enter() : 0u) {}
  ~GateLock() {
    if (gate_ != 0) gate_->leave(key_);
  }

 private:
  GateLock(const GateLock&);
  GateLock& operator=(const GateLock&);
  Gate* gate_;
  uint32_t key_;
};

}  // namespace hal
}  // namespace firmware
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_HAL_HAL_HPP
