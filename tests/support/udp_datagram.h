// SPDX-License-Identifier: MIT
// One datagram to a port on this machine, as a device on the network would send it; from
// `from` (a loopback address, for sender filters) when given.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <string>
#include <sys/socket.h>
#include <unistd.h>

namespace hx::testing {

inline bool sendUdpDatagram(int port, const std::string& bytes, const char* from = nullptr) {
  const int sender = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (sender < 0) return false;
  if (from != nullptr) {
    sockaddr_in local{};
    local.sin_family = AF_INET;
    ::inet_pton(AF_INET, from, &local.sin_addr);
    if (::bind(sender, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
      ::close(sender);
      return false;
    }
  }
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool sent = ::sendto(sender, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&to),
                             sizeof to) == static_cast<ssize_t>(bytes.size());
  ::close(sender);
  return sent;
}

}  // namespace hx::testing
