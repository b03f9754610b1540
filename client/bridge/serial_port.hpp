// A serial line in raw mode (termios), non-blocking, and the pseudo-terminal pair that stands in for one
// in tests and in the emulated firmware.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace eyeplant::bridge {

class SerialPort {
 public:
  // Opens DEVICE raw, 8N1, non-blocking, at `baud` (ignored by pseudo-terminals); throws with a sentence.
  explicit SerialPort(const std::string& device, int baud = 921600);
  // Takes an open descriptor (e.g. a pty master), sets it raw and non-blocking.
  explicit SerialPort(int fd);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Writes all of `bytes` (waits up to a millisecond for room); false when the line would not take them.
  bool write_all(std::span<const std::uint8_t> bytes);
  // Reads what is there without waiting; returns the count (0: nothing). Throws when the line is gone (e.g. the
  // other end of a pseudo-terminal closed).
  std::size_t read_some(std::span<std::uint8_t> out);
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

// A new pseudo-terminal pair: the master as a SerialPort-ready descriptor and the slave's device path.
struct PtyPair {
  int master = -1;
  std::string slave_path;
};
PtyPair open_pty();

}  // namespace eyeplant::bridge
