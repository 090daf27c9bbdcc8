#include "aimbot/sim/devices/lms_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "aimbot/hal/real/cola_a.hpp"
#include "aimbot/sim/devices/wire_encoding.hpp"

namespace aimbot::sim::devices {

LmsServer::LmsServer(int port, double scan_rate_hz) : scan_rate_hz_(scan_rate_hz) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw std::runtime_error(std::string("LMS emulator: socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  socklen_t len = sizeof a;
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(listen_fd_, 2) != 0 ||
      ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listen_fd_);
    throw std::runtime_error("LMS emulator: cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + why);
  }
  port_ = ntohs(a.sin_port);
  thread_ = std::thread([this] { serve(); });
}

LmsServer::~LmsServer() {
  stop_ = true;
  thread_.join();
  ::close(listen_fd_);
}

void LmsServer::publish(const hal::LaserScan& scan) {
  std::lock_guard<std::mutex> lock(mutex_);
  newest_ = scan;
}

void LmsServer::serve() {
  while (!stop_) {
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, 20) != 1) continue;
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    ++connections_;
    session(fd);
    subscribed_ = false;
    ::close(fd);
  }
}

void LmsServer::session(int fd) {
  namespace cmd = hal::real::command;
  hal::real::Framer framer;
  bool open = true;
  const auto send = [&](const std::string& body) {
    const std::string f = hal::real::frame(body);
    if (::send(fd, f.data(), f.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(f.size())) open = false;
  };
  // Scan frequency (1/100 Hz), sectors, resolution and angles (1/10000 deg).
  char scan_config[96];
  std::snprintf(scan_config, sizeof scan_config, "sRA LMPscancfg %lX 1 1388 FFF92230 225510", std::lround(scan_rate_hz_ * 100.0));
  std::uint32_t counter = 0;
  while (!stop_ && open) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 2) == 1) {
      char buf[4096];
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) return;  // the driver went away
      framer.feed(buf, static_cast<std::size_t>(n));
    }
    while (const auto c = framer.next()) {
      if (*c == cmd::kLogin) send("sAN SetAccessMode 1");
      else if (*c == cmd::kReadScanConfig) send(scan_config);
      else if (*c == cmd::kStartMeasuring) send("sAN LMCstartmeas 0");
      else if (*c == cmd::kDeviceState) send("sRA STlms 7 0 8 00:00:00 8 00:00:00 0");
      else if (*c == cmd::kSubscribeScans) {
        send("sEA LMDscandata 1");
        subscribed_ = true;
      } else if (*c == cmd::kUnsubscribeScans) {
        send("sEA LMDscandata 0");
        subscribed_ = false;
      } else {
        send("sFA 1");  // what the device answers to a command it does not know
      }
    }
    if (!subscribed_) continue;
    std::optional<hal::LaserScan> scan;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      scan = std::move(newest_);
      newest_.reset();
    }
    if (!scan) continue;
    send(lms_scan_telegram(*scan, ++counter, scan_rate_hz_));
    ++sent_;
  }
}

}  // namespace aimbot::sim::devices
