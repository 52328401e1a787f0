// SPDX-License-Identifier: MIT
#include "glove/byte_stream.h"

#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdexcept>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

namespace hx::glove {

namespace {

speed_t speedFor(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    default:
      throw std::runtime_error("unsupported baud rate " + std::to_string(baud) +
                               "; expected 9600, 19200, 38400, 57600 or 115200");
  }
}

int pollTimeoutMs(Duration timeout) {
  return static_cast<int>(
      std::max<std::int64_t>(0, std::chrono::duration_cast<std::chrono::milliseconds>(timeout).count()));
}

class SerialPort final : public ByteStream {
 public:
  SerialPort(std::string device, int baud) : device_(std::move(device)), speed_(speedFor(baud)) {
    if (!open())
      throw std::runtime_error("cannot open the serial device " + device_ + ": " + std::strerror(errno));
  }
  ~SerialPort() override { close(); }

  bool read(std::vector<std::uint8_t>& bytes, Duration timeout) override {
    if (fd_ < 0 && !reopen()) {
      // Still wait out the timeout, so a caller's loop keeps its pace while the glove is away.
      ::poll(nullptr, 0, pollTimeoutMs(timeout));
      return false;
    }
    pollfd poll_fd{fd_, POLLIN, 0};
    const int ready = ::poll(&poll_fd, 1, pollTimeoutMs(timeout));
    if (ready <= 0) return ready == 0 || errno == EINTR;
    if (poll_fd.revents & (POLLHUP | POLLERR | POLLNVAL)) return gone();
    std::uint8_t buffer[4096];
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return true;
    if (n <= 0) return gone();
    bytes.insert(bytes.end(), buffer, buffer + n);
    return true;
  }

  bool write(const std::string& bytes) override {
    if (fd_ < 0 && !reopen()) return false;
    if (::write(fd_, bytes.data(), bytes.size()) != static_cast<ssize_t>(bytes.size())) return gone();
    return true;
  }

  std::string description() const override { return "serial " + device_; }
  long long disconnects() const override { return disconnects_; }

 private:
  bool open() {
    fd_ = ::open(device_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) return false;
    termios tty{};
    if (::tcgetattr(fd_, &tty) == 0) {
      ::cfmakeraw(&tty);
      ::cfsetispeed(&tty, speed_);
      ::cfsetospeed(&tty, speed_);
      tty.c_cflag |= CLOCAL | CREAD;
      ::tcsetattr(fd_, TCSANOW, &tty);
    }
    return true;
  }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  bool gone() {
    close();
    ++disconnects_;
    last_attempt_ = clock_.now();
    return false;
  }
  // Try again at most every 200 ms, so an unplugged glove does not spin the CPU.
  bool reopen() {
    if (clock_.now() - last_attempt_ < std::chrono::milliseconds(200)) return false;
    last_attempt_ = clock_.now();
    return open();
  }

  std::string device_;
  speed_t speed_;
  int fd_ = -1;
  long long disconnects_ = 0;
  SessionClock clock_;
  Timestamp last_attempt_;
};

class UdpPort final : public ByteStream {
 public:
  explicit UdpPort(int port) : port_(port) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw std::runtime_error(std::string("cannot create a UDP socket: ") + std::strerror(errno));
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_ANY);
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
      const std::string reason = std::strerror(errno);
      ::close(fd_);
      throw std::runtime_error("cannot listen on UDP port " + std::to_string(port) + ": " + reason);
    }
  }
  ~UdpPort() override { ::close(fd_); }

  bool read(std::vector<std::uint8_t>& bytes, Duration timeout) override {
    pollfd poll_fd{fd_, POLLIN, 0};
    if (::poll(&poll_fd, 1, pollTimeoutMs(timeout)) <= 0) return true;
    std::uint8_t buffer[65536];
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
    if (n > 0) {
      bytes.insert(bytes.end(), buffer, buffer + n);
      // A datagram is a whole message: end its last line even if the sender did not.
      if (buffer[n - 1] != '\n') bytes.push_back('\n');
    }
    return true;
  }
  bool write(const std::string&) override { return true; }  // the ASCII protocol needs no commands
  std::string description() const override { return "UDP port " + std::to_string(port_); }
  long long disconnects() const override { return 0; }

 private:
  int port_;
  int fd_ = -1;
};

}  // namespace

std::unique_ptr<ByteStream> openSerialPort(const std::string& device, int baud) {
  return std::make_unique<SerialPort>(device, baud);
}

std::unique_ptr<ByteStream> openUdpPort(int port) { return std::make_unique<UdpPort>(port); }

}  // namespace hx::glove
