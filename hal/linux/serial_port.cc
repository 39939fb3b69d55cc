#include "hal/linux/serial_port.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace tactus::hal {
namespace {

bool BaudConstant(std::uint32_t baud, speed_t& out) {
  struct Rate {
    std::uint32_t baud;
    speed_t constant;
  };
  static const Rate kRates[] = {{9600, B9600},       {19200, B19200},     {38400, B38400},
                                {57600, B57600},     {115200, B115200},   {230400, B230400},
                                {460800, B460800},   {921600, B921600},   {1000000, B1000000},
                                {2000000, B2000000}, {3000000, B3000000}, {4000000, B4000000}};
  for (const Rate& r : kRates) {
    if (r.baud == baud) {
      out = r.constant;
      return true;
    }
  }
  return false;
}

}  // namespace

SerialPort::~SerialPort() { Close(); }

void SerialPort::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void SerialPort::Adopt(int fd) {
  Close();
  fd_ = fd;
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
}

std::string SerialPort::Open(const SerialConfig& config) {
  Close();
  speed_t speed = B0;
  if (!BaudConstant(config.baud, speed)) {
    return "not a standard baud rate: " + std::to_string(config.baud) +
           " (9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600, 1000000, 2000000, "
           "3000000, 4000000)";
  }
  const int fd = ::open(config.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return "cannot open " + config.device + ": " + std::strerror(errno);
  termios t{};
  if (::tcgetattr(fd, &t) != 0) {
    const int e = errno;
    ::close(fd);
    return config.device + " is not a serial line: " + std::strerror(e);
  }
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::cfsetispeed(&t, speed);
  ::cfsetospeed(&t, speed);
  if (::tcsetattr(fd, TCSANOW, &t) != 0) {
    const int e = errno;
    ::close(fd);
    return "cannot set " + config.device + " to raw " + std::to_string(config.baud) +
           " baud: " + std::strerror(e);
  }
  ::tcflush(fd, TCIOFLUSH);
  fd_ = fd;
  return "";
}

Status SerialPort::DoSend(const std::uint8_t* data, std::size_t length) {
  if (fd_ < 0) return Status::kOffline;
  if (length > link::kMaxFrameBytes) return Status::kInvalidArgument;
  const ssize_t n = ::write(fd_, data, length);
  if (n == static_cast<ssize_t>(length)) {
    ++counters_.sent;
    return Status::kOk;
  }
  // A partial write would cut a frame: the receiver's decoder drops it and resynchronises.
  ++counters_.send_busy;
  return Status::kBusy;
}

Status SerialPort::DoReceive(std::uint8_t* data, std::size_t capacity, std::size_t& length) {
  if (fd_ < 0) return Status::kOffline;
  std::uint8_t byte = 0;
  while (::read(fd_, &byte, 1) == 1) {
    const Status s = decoder_.Push(byte);
    if (decoder_.skipped() != skipped_seen_ || decoder_.dropped() != corrupt_seen_) {
      counters_.rejected +=
          (decoder_.skipped() - skipped_seen_) + (decoder_.dropped() - corrupt_seen_);
      skipped_seen_ = decoder_.skipped();
      corrupt_seen_ = decoder_.dropped();
    }
    if (s != Status::kOk) continue;
    const link::Frame& f = decoder_.frame();
    const std::size_t n = link::kHeaderBytes + f.length + 2;
    if (n > capacity) {
      ++counters_.truncated;
      continue;
    }
    length = link::EncodeFrame(f.type, f.sequence, f.payload.data(), f.length, data);
    ++counters_.received;
    return Status::kOk;
  }
  return Status::kBusy;
}

}  // namespace tactus::hal
