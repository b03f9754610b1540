#include "bridge/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace eyeplant::bridge {

namespace {
void make_raw(int fd, int baud, const std::string& what) {
  termios t{};
  if (tcgetattr(fd, &t) != 0) throw std::runtime_error(what + " is not a serial line: " + std::strerror(errno));
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  const speed_t speed = baud >= 921600 ? B921600 : baud >= 460800 ? B460800 : baud >= 230400 ? B230400 : B115200;
  cfsetispeed(&t, speed);
  cfsetospeed(&t, speed);
  if (tcsetattr(fd, TCSANOW, &t) != 0) throw std::runtime_error("cannot set " + what + " raw: " + std::strerror(errno));
  const int flags = fcntl(fd, F_GETFL);
  if (flags < 0 || fcntl(fd, F_SETFL, flags | O_NONBLOCK) != 0)
    throw std::runtime_error("cannot make " + what + " non-blocking");
}
}  // namespace

SerialPort::SerialPort(const std::string& device, int baud) {
  fd_ = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("cannot open the serial line '" + device + "': " + std::strerror(errno));
  try {
    make_raw(fd_, baud, "'" + device + "'");
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

SerialPort::SerialPort(int fd) : fd_(fd) {
  try {
    make_raw(fd_, 921600, "the pseudo-terminal");
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

bool SerialPort::write_all(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return false;
    pollfd p{fd_, POLLOUT, 0};
    if (::poll(&p, 1, 1) <= 0) return false;
  }
  return true;
}

std::size_t SerialPort::read_some(std::span<std::uint8_t> out) {
  const ssize_t n = ::read(fd_, out.data(), out.size());
  if (n > 0) return static_cast<std::size_t>(n);
  if (n < 0 && errno != EAGAIN && errno != EINTR)
    throw std::runtime_error(std::string("the serial line failed: ") + std::strerror(errno));
  return 0;
}

PtyPair open_pty() {
  const int m = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (m < 0 || grantpt(m) != 0 || unlockpt(m) != 0)
    throw std::runtime_error(std::string("cannot open a pseudo-terminal: ") + std::strerror(errno));
  char name[128];
  if (ptsname_r(m, name, sizeof name) != 0) throw std::runtime_error("cannot name the pseudo-terminal's slave");
  return {m, name};
}

}  // namespace eyeplant::bridge
