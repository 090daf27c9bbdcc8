#include "aimbot/hal/real/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace aimbot::hal::real {
namespace {

speed_t speed_of(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    default: throw DeviceError("serial: unsupported baud rate " + std::to_string(baud));
  }
}

}  // namespace

SerialPort::SerialPort(const std::string& path, int baud) : path_(path) {
  const speed_t speed = speed_of(baud);
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw DeviceError(path + ": " + std::strerror(errno));
  termios t{};
  if (tcgetattr(fd_, &t) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw DeviceError(path + ": not a serial port: " + why);
  }
  cfmakeraw(&t);  // 8 data bits, no parity, no echo, no line editing
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB);
  t.c_cflag |= CLOCAL | CREAD;
  cfsetispeed(&t, speed);
  cfsetospeed(&t, speed);
  if (tcsetattr(fd_, TCSANOW, &t) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw DeviceError(path + ": cannot set " + std::to_string(baud) + " 8N1: " + why);
  }
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::write(const std::uint8_t* data, std::size_t n) {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd_, data + done, n - done);
    if (w < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{fd_, POLLOUT, 0};
      if (poll(&p, 1, 200) != 1) throw DeviceError(path_ + ": write timed out");
      continue;
    }
    if (w <= 0) throw DeviceError(path_ + ": write: " + std::strerror(errno));
    done += static_cast<std::size_t>(w);
  }
}

std::size_t SerialPort::read_exact(std::uint8_t* data, std::size_t n, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::size_t got = 0;
  while (got < n) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) break;
    pollfd p{fd_, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(left));
    if (ready < 0 && errno != EINTR) throw DeviceError(path_ + ": poll: " + std::strerror(errno));
    if (ready <= 0) continue;
    if (p.revents & (POLLHUP | POLLERR) && !(p.revents & POLLIN)) throw DeviceError(path_ + ": the device is gone");
    const ssize_t r = ::read(fd_, data + got, n - got);
    if (r < 0 && (errno == EAGAIN || errno == EINTR)) continue;
    if (r < 0) throw DeviceError(path_ + ": read: " + std::strerror(errno));
    if (r == 0) throw DeviceError(path_ + ": the device is gone");
    got += static_cast<std::size_t>(r);
  }
  return got;
}

void SerialPort::flush_input() { tcflush(fd_, TCIFLUSH); }

}  // namespace aimbot::hal::real
