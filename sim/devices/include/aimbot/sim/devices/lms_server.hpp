// A loopback TCP server that is the simulated robot's SICK LMS1xx: it
// answers the CoLa-A session the driver runs (log in, scan configuration,
// start, status, subscribe) and streams each scan it is given as an
// LMDscandata telegram, one connection at a time, for as long as it lives.
// Thread-safe: publish() from the simulation, the session on its own thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "aimbot/hal/types.hpp"

namespace aimbot::sim::devices {

class LmsServer {
 public:
  // Listens on 127.0.0.1:port (0: a free port). Throws std::runtime_error
  // when it cannot.
  LmsServer(int port, double scan_rate_hz);
  ~LmsServer();
  LmsServer(const LmsServer&) = delete;
  LmsServer& operator=(const LmsServer&) = delete;

  int port() const { return port_; }
  // The newest scan; a subscribed client gets it once.
  void publish(const hal::LaserScan& scan);
  int connections() const { return connections_; }
  std::uint32_t scans_sent() const { return sent_; }
  bool client_subscribed() const { return subscribed_; }

 private:
  void serve();
  void session(int fd);
  double scan_rate_hz_;
  int listen_fd_ = -1, port_ = 0;
  std::mutex mutex_;
  std::optional<hal::LaserScan> newest_;
  std::atomic<int> connections_{0};
  std::atomic<std::uint32_t> sent_{0};
  std::atomic<bool> subscribed_{false}, stop_{false};
  std::thread thread_;
};

}  // namespace aimbot::sim::devices
