// What every driver here shares: a worker thread that talks to the device,
// the newest reading it hands to the robot program (taken once, never
// twice), and the driver's status, all behind one mutex.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

namespace aimbot::hal::real {

template <typename Reading, typename Status>
class DeviceWorker {
 public:
  ~DeviceWorker() { stop(); }
  template <typename Run>
  void start(Run run) {
    thread_ = std::thread(std::move(run));
  }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  bool stopping() const { return stop_; }
  const std::atomic<bool>& stop_flag() const { return stop_; }
  // Sleeps up to seconds, returning early when stopping.
  void pause(double seconds) const {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!stop_ && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  void publish(Reading r) {
    std::lock_guard<std::mutex> lock(mutex_);
    newest_ = std::move(r);
  }
  std::optional<Reading> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<Reading> r = std::move(newest_);
    newest_.reset();
    return r;
  }
  template <typename Change>
  void update(Change change) {
    std::lock_guard<std::mutex> lock(mutex_);
    change(status_);
  }
  Status status() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
  }

 private:
  mutable std::mutex mutex_;
  std::optional<Reading> newest_;
  Status status_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace aimbot::hal::real
