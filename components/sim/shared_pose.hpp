// The vehicle pose shared between the flight loop (writer) and the emulated
// laser's thread (reader): a pose behind a mutex.
#ifndef PASILLO_COMPONENTS_SIM_SHARED_POSE_HPP
#define PASILLO_COMPONENTS_SIM_SHARED_POSE_HPP

#include <mutex>

#include "sim/world.hpp"

namespace pasillo {
namespace simproc {

/// A thread-safe pose [m, rad].
class SharedPose {
 public:
  explicit SharedPose(const sim::Pose& initial = sim::Pose{}) : pose_(initial) {}
  void set(const sim::Pose& pose) {
    std::lock_guard<std::mutex> lock(mutex_);
    pose_ = pose;
  }
  sim::Pose get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return pose_;
  }

 private:
  mutable std::mutex mutex_;
  sim::Pose pose_;
};

}  // namespace simproc
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_SIM_SHARED_POSE_HPP
