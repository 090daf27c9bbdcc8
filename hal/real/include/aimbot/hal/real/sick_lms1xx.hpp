// The SICK LMS1xx driver (issue 13): a hal::LaserScanner over TCP, CoLa-A
// (cola_a.hpp). A worker thread connects, logs in, reads the scan
// configuration, starts measuring, waits until the device is ready (STlms
// status 7), subscribes to LMDscandata and parses every telegram; the robot
// program's take_scan() only takes the newest parsed scan, never blocks.
//
// Failure: every wait has a timeout; a dropped connection, a device that
// stops answering (no telegram for reply_timeout_s) or refuses a command is
// closed and connected again every reconnect_period_s, for ever, its reason
// kept in status(). A malformed telegram is counted and dropped; a telegram
// whose scan counter repeats is counted and not passed on as new; one that
// jumps is passed on and the scans lost counted. Stamps: the clock given
// (the robot's) at the moment the telegram was complete.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "aimbot/hal/interfaces.hpp"
#include "aimbot/hal/real/cola_a.hpp"
#include "aimbot/hal/real/device_worker.hpp"

namespace aimbot::hal::real {

struct SickLms1xxConfig {
  std::string host = "192.168.0.1";  // the LMS100's factory address
  int port = 2111;
  double connect_timeout_s = 2.0;
  double reply_timeout_s = 2.0;      // per command, and between scans once streaming
  double ready_timeout_s = 30.0;     // the mirror spinning up after LMCstartmeas
  double reconnect_period_s = 1.0;
};

struct SickLms1xxStatus {
  bool streaming = false;
  std::size_t scans = 0, connections = 0, malformed = 0, repeats = 0, lost = 0;
  std::string last_error;  // why the last connection ended (empty: none yet)
};

class SickLms1xx : public LaserScanner {
 public:
  // `clock` must outlive this. Starts the worker at once.
  SickLms1xx(const SickLms1xxConfig& config, const Clock& clock);
  ~SickLms1xx() override;  // unsubscribes when connected, joins the worker
  SickLms1xx(const SickLms1xx&) = delete;
  SickLms1xx& operator=(const SickLms1xx&) = delete;

  std::optional<LaserScan> take_scan() override;
  SickLms1xxStatus status() const;

 private:
  void run();
  void session(int fd);
  SickLms1xxConfig config_;
  const Clock& clock_;
  DeviceWorker<LaserScan, SickLms1xxStatus> worker_;  // last: stopped first
};

}  // namespace aimbot::hal::real
