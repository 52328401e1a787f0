// SPDX-License-Identifier: MIT
#include "glove/byte_stream.h"

#include <arpa/inet.h>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fcntl.h>
#include <netinet/in.h>
#include <optional>
#include <poll.h>
#include <stdexcept>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include "core/error.h"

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

in_addr ipv4(const std::string& text, const std::string& spec) {
  in_addr address{};
  if (::inet_pton(AF_INET, text.c_str(), &address) != 1) {
    throwInvalidArgument("udp:", expectedGot("an IPv4 address in '" + spec + "'", "'" + text + "'"));
  }
  return address;
}

class UdpPort final : public ByteStream {
 public:
  explicit UdpPort(const UdpEndpoint& endpoint) : endpoint_(endpoint) {
    const std::string spec = "udp:" + endpoint.address + ":" + std::to_string(endpoint.port);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(endpoint.port));
    address.sin_addr = ipv4(endpoint.address, spec);
    if (!endpoint.from.empty()) from_ = ipv4(endpoint.from, spec);
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw std::runtime_error(std::string("cannot create a UDP socket: ") + std::strerror(errno));
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
      const std::string reason = std::strerror(errno);
      ::close(fd_);
      throw std::runtime_error("cannot listen on UDP " + endpoint.address + " port " +
                               std::to_string(endpoint.port) + ": " + reason);
    }
  }
  ~UdpPort() override { ::close(fd_); }

  bool read(std::vector<std::uint8_t>& bytes, Duration timeout) override {
    pollfd poll_fd{fd_, POLLIN, 0};
    if (::poll(&poll_fd, 1, pollTimeoutMs(timeout)) <= 0) return true;
    std::uint8_t buffer[65536];
    sockaddr_in sender{};
    socklen_t sender_size = sizeof sender;
    const ssize_t n =
        ::recvfrom(fd_, buffer, sizeof buffer, 0, reinterpret_cast<sockaddr*>(&sender), &sender_size);
    if (n > 0 && from_ && sender.sin_addr.s_addr != from_->s_addr) {
      ++refused_;  // not the glove that was named: no sample of it reaches the session
      return true;
    }
    if (n > 0) {
      bytes.insert(bytes.end(), buffer, buffer + n);
      // A datagram is a whole message: end its last line even if the sender did not.
      if (buffer[n - 1] != '\n') bytes.push_back('\n');
    }
    return true;
  }
  bool write(const std::string&) override { return true; }  // the ASCII protocol needs no commands
  std::string description() const override {
    return "UDP " + endpoint_.address + " port " + std::to_string(endpoint_.port) +
           (endpoint_.from.empty() ? std::string() : " from " + endpoint_.from);
  }
  long long disconnects() const override { return 0; }
  long long refused() const override { return refused_; }

 private:
  UdpEndpoint endpoint_;
  std::optional<in_addr> from_;
  int fd_ = -1;
  long long refused_ = 0;
};

}  // namespace

std::unique_ptr<ByteStream> openSerialPort(const std::string& device, int baud) {
  return std::make_unique<SerialPort>(device, baud);
}

UdpEndpoint parseUdpEndpoint(const std::string& spec) {
  // udp:[ADDRESS:]PORT[,from=HOST]
  const std::string body = spec.starts_with("udp:") ? spec.substr(4) : spec;
  const auto comma = body.find(',');
  const std::string where = body.substr(0, comma);
  UdpEndpoint endpoint;
  if (comma != std::string::npos) {
    const std::string option = body.substr(comma + 1);
    if (!option.starts_with("from=") || option.size() == 5) {
      throwInvalidArgument("udp:",
                           expectedGot("',from=HOST' after the port in '" + spec + "'", "'" + option + "'"));
    }
    endpoint.from = option.substr(5);
  }
  const auto colon = where.rfind(':');
  if (colon != std::string::npos) endpoint.address = where.substr(0, colon);
  const std::string port = colon == std::string::npos ? where : where.substr(colon + 1);
  int value = 0;
  const auto [end, error] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (error != std::errc() || end != port.data() + port.size() || value <= 0 || value > 65535) {
    throwInvalidArgument("udp:",
                         expectedGot("a port number from 1 to 65535 in '" + spec + "'", "'" + port + "'"));
  }
  endpoint.port = value;
  return endpoint;
}

std::unique_ptr<ByteStream> openUdpPort(const UdpEndpoint& endpoint) {
  return std::make_unique<UdpPort>(endpoint);
}

}  // namespace hx::glove
