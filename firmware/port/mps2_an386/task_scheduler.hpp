// The four app tasks run to completion by priority, as SYS/BIOS would
// dispatch them on the F28335 but without preemption: a task runs when its
// semaphore has been posted (the 10 ms clocks from the tick interrupt, decode
// and navigation by the app), the highest priority first; idle: WFI.
#ifndef PASILLO_FIRMWARE_PORT_MPS2_AN386_TASK_SCHEDULER_HPP
#define PASILLO_FIRMWARE_PORT_MPS2_AN386_TASK_SCHEDULER_HPP

#include <stdint.h>

#include "firmware/app/task_set.hpp"
#include "firmware/hal/hal.hpp"

namespace pasillo {
namespace mps2 {

/// A counting semaphore with one poster context (an interrupt or the tasks) and the
/// scheduler as its only taker: posted and taken counters, no lock.
class TaskSemaphore final : public firmware::hal::Semaphore {
 public:
  void post() override { posted_ = posted_ + 1u; }
  bool pending() const { return posted_ != taken_; }
  void take() { taken_ = taken_ + 1u; }

 private:
  volatile uint32_t posted_ = 0u;
  volatile uint32_t taken_ = 0u;
};

class TaskScheduler {
 public:
  /// Priorities of the app's task set (firmware::TaskSet, deadline-monotonic).
  void set_priorities(const firmware::TaskSet& tasks);
  TaskSemaphore& semaphore(firmware::TaskId id) { return semaphores_[id]; }
  /// The posted task of highest priority, taken; kTaskCount when none (then the caller
  /// may sleep: wait_for_interrupt()).
  firmware::TaskId take_next();
  /// Sleeps until an interrupt unless a task is pending (no lost wake-up).
  void wait_for_interrupt();

 private:
  TaskSemaphore semaphores_[firmware::kTaskCount];
  uint8_t priority_[firmware::kTaskCount] = {};
};

}  // namespace mps2
}  // namespace pasillo

#endif  // PASILLO_FIRMWARE_PORT_MPS2_AN386_TASK_SCHEDULER_HPP
