// The run-to-completion priority scheduler (see task_scheduler.hpp).
#include "firmware/port/mps2_an386/task_scheduler.hpp"

#include "firmware/port/mps2_an386/mps2_regs.hpp"

namespace pasillo {
namespace mps2 {

void TaskScheduler::set_priorities(const firmware::TaskSet& tasks) {
  for (uint32_t i = 0; i < firmware::kTaskCount; ++i) priority_[i] = tasks.task[i].priority;
}

firmware::TaskId TaskScheduler::take_next() {
  uint32_t best = firmware::kTaskCount;
  for (uint32_t i = 0; i < firmware::kTaskCount; ++i) {
    if (semaphores_[i].pending() &&
        (best == firmware::kTaskCount || priority_[i] > priority_[best])) {
      best = i;
    }
  }
  if (best != firmware::kTaskCount) semaphores_[best].take();
  return static_cast<firmware::TaskId>(best);
}

void TaskScheduler::wait_for_interrupt() {
  // PRIMASK set: an interrupt still wakes WFI but runs only after the check.
  const uint32_t key = irq_save();
  bool any = false;
  for (uint32_t i = 0; i < firmware::kTaskCount; ++i) any = any || semaphores_[i].pending();
  if (!any) __asm volatile("wfi" ::: "memory");
  irq_restore(key);
}

}  // namespace mps2
}  // namespace pasillo
