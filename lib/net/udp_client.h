#pragma once

#include <netinet/in.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ss2d {

// A connected-less UDP client for the rcssserver protocol.
//
// The server answers `init` from a fresh port dedicated to this client; every datagram we
// receive updates the destination, so later commands reach that port (as the protocol asks).
// receive() waits with poll() and a timeout, so the decision loop is never blocked for longer
// than it asks for.
class UdpClient {
  public:
    enum class Status { Message, Timeout, Error };

    UdpClient(const UdpClient&) = delete;
    UdpClient& operator=(const UdpClient&) = delete;
    UdpClient(UdpClient&& other) noexcept;
    UdpClient& operator=(UdpClient&& other) noexcept;
    ~UdpClient();

    // Resolves host (name or dotted quad) and opens a socket aimed at host:port.
    static std::optional<UdpClient> open(const std::string& host, std::uint16_t port,
                                         std::string* error);

    // Sends one datagram; the trailing '\0' the server expects is appended.
    bool send(std::string_view message);

    // Waits up to timeout_ms (0: poll once, <0: forever) for one datagram.
    Status receive(std::string& out, int timeout_ms);

    std::uint16_t destinationPort() const;
    const std::string& lastError() const { return last_error_; }

  private:
    UdpClient() = default;

    int fd_ = -1;
    sockaddr_in dest_{};
    std::string buffer_;
    std::string last_error_;
};

}  // namespace ss2d
