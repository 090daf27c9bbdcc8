// A serial port for the drivers: raw 8N1 at a given baud rate through
// termios, reads with a deadline. Works on a pseudo-terminal too (the tests'
// device emulators), where the baud rate is ignored.
// Failure: opening throws DeviceError naming the path; read_exact() returns
// how many bytes arrived before the deadline (a short read is the caller's
// to report); write() throws DeviceError when the device is gone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace aimbot::hal::real {

class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SerialPort {
 public:
  SerialPort(const std::string& path, int baud);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  void write(const std::uint8_t* data, std::size_t n);
  // Up to n bytes, waiting at most timeout_s in all.
  std::size_t read_exact(std::uint8_t* data, std::size_t n, double timeout_s);
  // Drops whatever is waiting (resynchronising after a bad packet).
  void flush_input();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace aimbot::hal::real
