// A loopback TCP server that speaks the SICK LMS1xx's CoLa-A well enough to
// test the driver without the device: it answers the session's commands and,
// once subscribed, streams a scan every period_ms (541 beams, range of beam i
// = 1000 + i mm), with faults on request: drop the first connection after
// some scans, go silent, send malformed telegrams, repeat a scan counter.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "aimbot/hal/real/cola_a.hpp"

namespace aimbot::test {

struct LmsFaults {
  int drop_first_connection_after = -1;  // scans; -1: never
  int silent_after = -1;                 // scans, on the first connection
  int malformed_every = 0;               // every N-th scan malformed; 0: none
  int repeat_every = 0;                  // every N-th scan repeats the last counter
  bool refuse_login = false;
  int period_ms = 20;
};

class LmsEmulator {
 public:
  explicit LmsEmulator(LmsFaults faults = {}) : faults_(faults) {
    listen_fd_ = socket(AF_INET, SOCK_STREAM, 0);
    const int one = 1;
    setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    listen(listen_fd_, 4);
    thread_ = std::thread([this] { serve(); });
  }
  ~LmsEmulator() {
    stop_ = true;
    thread_.join();
    close(listen_fd_);
  }
  int port() const { return port_; }
  int connections() const { return connections_; }
  int unsubscribed() const { return unsubscribed_; }
  int distinct_sent() const { return distinct_sent_; }  // scans with a new counter

 private:
  static std::string hex(unsigned v) {
    char s[16];
    std::snprintf(s, sizeof s, "%X", v);
    return s;
  }
  std::string scan(unsigned counter) const {
    std::string t = "sSN LMDscandata 1 1 89A27F 0 0 ";
    t += hex(counter);
    t += ' ';
    t += hex(counter);
    t += " 5E8F1C 5E9C8A 0 0 0 0 0 1388 168 0 1 DIST1 3F800000 00000000 FFF92230 1388 21D";
    for (unsigned i = 0; i < 541; ++i) {
      t += ' ';
      t += hex(1000 + i);
    }
    t += " 0 0 0 0 0 0";
    return t;
  }
  void serve() {
    while (!stop_) {
      pollfd p{listen_fd_, POLLIN, 0};
      if (poll(&p, 1, 20) != 1) continue;
      const int fd = accept(listen_fd_, nullptr, nullptr);
      if (fd < 0) continue;
      ++connections_;
      session(fd, connections_ == 1);
      close(fd);
    }
  }
  void send_telegram(int fd, const std::string& body) {
    const std::string f = hal::real::frame(body);
    if (::send(fd, f.data(), f.size(), MSG_NOSIGNAL) < 0) closed_ = true;
  }
  void session(int fd, bool first) {
    hal::real::Framer framer;
    bool subscribed = false;
    int sent = 0, status_asks = 0;
    unsigned counter = 0;
    closed_ = false;
    auto next_scan = std::chrono::steady_clock::now();
    while (!stop_ && !closed_) {
      pollfd p{fd, POLLIN, 0};
      if (poll(&p, 1, 2) == 1) {
        char buf[4096];
        const ssize_t n = recv(fd, buf, sizeof buf, 0);
        if (n <= 0) return;
        framer.feed(buf, static_cast<std::size_t>(n));
      }
      while (const auto cmd = framer.next()) {
        if (*cmd == hal::real::command::kLogin) send_telegram(fd, faults_.refuse_login ? "sAN SetAccessMode 0" : "sAN SetAccessMode 1");
        else if (*cmd == hal::real::command::kReadScanConfig) send_telegram(fd, "sRA LMPscancfg 1388 1 1388 FFF92230 225510");
        else if (*cmd == hal::real::command::kStartMeasuring) send_telegram(fd, "sAN LMCstartmeas 0");
        else if (*cmd == hal::real::command::kDeviceState) send_telegram(fd, ++status_asks < 3 ? "sRA STlms 3 0 8 00:00:00 8 00:00:00 0" : "sRA STlms 7 0 8 00:00:00 8 00:00:00 0");
        else if (*cmd == hal::real::command::kSubscribeScans) {
          send_telegram(fd, "sEA LMDscandata 1");
          subscribed = true;
          next_scan = std::chrono::steady_clock::now();
        } else if (*cmd == hal::real::command::kUnsubscribeScans) {
          ++unsubscribed_;
          send_telegram(fd, "sEA LMDscandata 0");
        } else {
          send_telegram(fd, "sFA 1");
        }
      }
      if (!subscribed || std::chrono::steady_clock::now() < next_scan) continue;
      next_scan += std::chrono::milliseconds(faults_.period_ms);
      if (first && faults_.drop_first_connection_after >= 0 && sent >= faults_.drop_first_connection_after) return;
      if (first && faults_.silent_after >= 0 && sent >= faults_.silent_after) continue;
      ++sent;
      if (faults_.malformed_every > 0 && sent % faults_.malformed_every == 0) {
        std::string bad = scan(counter);
        bad.resize(bad.size() / 2);
        send_telegram(fd, bad);
        continue;
      }
      const bool repeat = faults_.repeat_every > 0 && sent % faults_.repeat_every == 0;
      if (!repeat) ++counter;
      send_telegram(fd, scan(counter));
      if (!repeat) ++distinct_sent_;
    }
  }

  LmsFaults faults_;
  int listen_fd_ = -1, port_ = 0;
  std::atomic<int> connections_{0}, unsubscribed_{0}, distinct_sent_{0};
  std::atomic<bool> stop_{false};
  bool closed_ = false;
  std::thread thread_;
};

}  // namespace aimbot::test
