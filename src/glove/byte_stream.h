// SPDX-License-Identifier: MIT
/// @file Byte streams from live gloves: a serial device (termios, raw mode) or a UDP port.
/// Both reopen themselves when the device goes away, so a glove that is unplugged and
/// plugged in again does not end the session.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/clock.h"

namespace hx::glove {

class ByteStream {
 public:
  virtual ~ByteStream() = default;
  /// Appends what arrives within `timeout` to `bytes`. Returns false when the device is gone
  /// (it is then reopened on a later call).
  virtual bool read(std::vector<std::uint8_t>& bytes, Duration timeout) = 0;
  /// @returns false when the device is gone.
  virtual bool write(const std::string& bytes) = 0;
  virtual std::string description() const = 0;
  /// How many times the device went away.
  virtual long long disconnects() const = 0;
  /// Datagrams dropped because they came from a sender that was not named.
  virtual long long refused() const { return 0; }
};

/// A serial device such as /dev/ttyUSB0, 8N1 raw, at `baud` (9600 to 115200).
/// @throws std::runtime_error naming the device when it cannot be opened at first.
std::unique_ptr<ByteStream> openSerialPort(const std::string& device, int baud);

/// Where a glove's datagrams are listened for, and from whom they are taken.
struct UdpEndpoint {
  /// The interface: loopback unless another is named, so that nobody else on the network
  /// can feed samples (and so contacts) into a session. "0.0.0.0" is every interface.
  std::string address = "127.0.0.1";
  int port = 0;
  /// Only datagrams from this IPv4 address are taken; the others are dropped and counted.
  std::string from;
};

/// Reads `udp:PORT`, `udp:ADDRESS:PORT` and either with `,from=HOST` (an IPv4 address).
/// @throws std::invalid_argument naming the spec and what was expected.
UdpEndpoint parseUdpEndpoint(const std::string& spec);

/// Datagrams arriving at a UDP endpoint.
/// @throws std::runtime_error when the port cannot be bound.
std::unique_ptr<ByteStream> openUdpPort(const UdpEndpoint& endpoint);

}  // namespace hx::glove
