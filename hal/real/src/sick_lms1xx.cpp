#include "aimbot/hal/real/sick_lms1xx.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace aimbot::hal::real {
namespace {

using SteadyClock = std::chrono::steady_clock;

class ConnectionLost : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

int connect_to(const SickLms1xxConfig& c) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(c.host.c_str(), std::to_string(c.port).c_str(), &hints, &found) != 0 || !found)
    throw ConnectionLost("cannot resolve " + c.host);
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    freeaddrinfo(found);
    throw ConnectionLost(std::string("socket: ") + std::strerror(errno));
  }
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
  const int rc = ::connect(fd, found->ai_addr, found->ai_addrlen);
  freeaddrinfo(found);
  if (rc != 0 && errno != EINPROGRESS) {
    const std::string why = std::strerror(errno);
    close(fd);
    throw ConnectionLost("connect to " + c.host + ":" + std::to_string(c.port) + ": " + why);
  }
  pollfd p{fd, POLLOUT, 0};
  int error = 0;
  socklen_t len = sizeof error;
  if (poll(&p, 1, static_cast<int>(c.connect_timeout_s * 1000)) != 1 || getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &len) != 0 || error != 0) {
    close(fd);
    throw ConnectionLost("connect to " + c.host + ":" + std::to_string(c.port) + ": " + (error ? std::strerror(error) : "timed out"));
  }
  return fd;
}

void send_all(int fd, const std::string& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{fd, POLLOUT, 0};
      if (poll(&p, 1, 1000) != 1) throw ConnectionLost("send timed out");
      continue;
    }
    if (n <= 0) throw ConnectionLost(std::string("send: ") + std::strerror(errno));
    sent += static_cast<std::size_t>(n);
  }
}

// Telegram bodies from one connection, each within a deadline.
class Link {
 public:
  Link(int fd, const std::atomic<bool>& stop) : fd_(fd), stop_(stop) {}
  // The next telegram within timeout_s; ConnectionLost when it does not come.
  std::string next(double timeout_s) {
    const auto deadline = SteadyClock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      if (std::optional<std::string> t = framer_.next()) return *t;
      if (stop_) throw ConnectionLost("stopping");
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - SteadyClock::now()).count();
      if (left <= 0) throw ConnectionLost("no telegram for " + std::to_string(timeout_s) + " s");
      pollfd p{fd_, POLLIN, 0};
      const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left, 100)));
      if (ready < 0 && errno != EINTR) throw ConnectionLost(std::string("poll: ") + std::strerror(errno));
      if (ready <= 0) continue;
      char buf[8192];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n == 0) throw ConnectionLost("the device closed the connection");
      if (n < 0 && errno != EAGAIN && errno != EINTR) throw ConnectionLost(std::string("recv: ") + std::strerror(errno));
      if (n > 0) framer_.feed(buf, static_cast<std::size_t>(n));
    }
  }
  // Sends a command and returns the reply whose second field names the
  // same method (scan telegrams arriving meanwhile are skipped).
  std::string ask(const std::string& command, double timeout_s) {
    send_all(fd_, frame(command));
    const std::string method = command.substr(command.find(' ') + 1, command.find(' ', command.find(' ') + 1) - command.find(' ') - 1);
    const auto deadline = SteadyClock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      const double left = std::chrono::duration<double>(deadline - SteadyClock::now()).count();
      if (left <= 0) throw ConnectionLost("no reply to '" + command + "'");
      const std::string reply = next(left);
      if (reply.rfind("sFA", 0) == 0) throw ConnectionLost("'" + command + "' refused: " + reply);
      if (reply.find(" " + method) != std::string::npos) return reply;
    }
  }

 private:
  int fd_;
  const std::atomic<bool>& stop_;
  Framer framer_;
};

}  // namespace

SickLms1xx::SickLms1xx(const SickLms1xxConfig& config, const Clock& clock) : config_(config), clock_(clock) {
  worker_.start([this] { run(); });
}

SickLms1xx::~SickLms1xx() { worker_.stop(); }

std::optional<LaserScan> SickLms1xx::take_scan() { return worker_.take(); }

SickLms1xxStatus SickLms1xx::status() const { return worker_.status(); }

void SickLms1xx::run() {
  while (!worker_.stopping()) {
    int fd = -1;
    try {
      fd = connect_to(config_);
      worker_.update([](SickLms1xxStatus& s) { ++s.connections; });
      session(fd);
    } catch (const ConnectionLost& e) {
      const bool stopping = worker_.stopping();
      worker_.update([&](SickLms1xxStatus& s) {
        s.streaming = false;
        if (!stopping) s.last_error = e.what();
      });
    }
    if (fd >= 0) close(fd);
    worker_.pause(config_.reconnect_period_s);
  }
}

void SickLms1xx::session(int fd) {
  Link link(fd, worker_.stop_flag());
  const double t = config_.reply_timeout_s;
  if (link.ask(command::kLogin, t) != "sAN SetAccessMode 1") throw ConnectionLost("login refused (the password?)");
  link.ask(command::kReadScanConfig, t);
  link.ask(command::kStartMeasuring, t);
  // Ready when the status field of "sRA STlms <status> ..." is 7.
  const auto ready_by = SteadyClock::now() + std::chrono::duration<double>(config_.ready_timeout_s);
  while (link.ask(command::kDeviceState, t).rfind("sRA STlms 7", 0) != 0) {
    if (SteadyClock::now() > ready_by) throw ConnectionLost("the device did not become ready");
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  link.ask(command::kSubscribeScans, t);
  worker_.update([](SickLms1xxStatus& s) { s.streaming = true; });
  ScanSequence sequence;
  while (!worker_.stopping()) {
    std::string body;
    try {
      body = link.next(t);
    } catch (const ConnectionLost&) {
      if (worker_.stopping()) break;
      throw;
    }
    if (body.find("LMDscandata") == std::string::npos || body.rfind("sSN", 0) != 0) continue;  // a late reply
    const Stamp stamp = clock_.now();
    try {
      const ScanTelegram scan = parse_scan_telegram(body);
      const bool repeat = sequence.add(scan.scan_counter) == ScanSequence::Step::kRepeat;
      if (!repeat) worker_.publish(to_laser_scan(scan, stamp));
      worker_.update([&](SickLms1xxStatus& s) {
        s.repeats = sequence.repeats();
        s.lost = sequence.lost();
        if (!repeat) ++s.scans;
      });
    } catch (const TelegramError& e) {
      worker_.update([&](SickLms1xxStatus& s) {
        ++s.malformed;
        s.last_error = e.what();
      });
    }
  }
  try {
    send_all(fd, frame(command::kUnsubscribeScans));
  } catch (const ConnectionLost&) {
  }
}

}  // namespace aimbot::hal::real
