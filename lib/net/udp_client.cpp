#include "net/udp_client.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace ss2d {

namespace {
// Larger than any message rcssserver sends (its own buffer is 8192 bytes).
constexpr std::size_t kMaxDatagram = 16384;
}  // namespace

UdpClient::UdpClient(UdpClient&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      dest_(other.dest_),
      buffer_(std::move(other.buffer_)),
      last_error_(std::move(other.last_error_)) {}

UdpClient& UdpClient::operator=(UdpClient&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = std::exchange(other.fd_, -1);
        dest_ = other.dest_;
        buffer_ = std::move(other.buffer_);
        last_error_ = std::move(other.last_error_);
    }
    return *this;
}

UdpClient::~UdpClient() {
    if (fd_ >= 0) ::close(fd_);
}

std::optional<UdpClient> UdpClient::open(const std::string& host, std::uint16_t port,
                                         std::string* error) {
    auto fail = [&](const std::string& why) -> std::optional<UdpClient> {
        if (error) *error = why;
        return std::nullopt;
    };

    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* found = nullptr;
    if (int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &found); rc != 0 || !found) {
        return fail("cannot resolve host '" + host + "': " + ::gai_strerror(rc));
    }
    UdpClient client;
    std::memcpy(&client.dest_, found->ai_addr, sizeof(sockaddr_in));
    ::freeaddrinfo(found);
    client.dest_.sin_port = htons(port);

    client.fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (client.fd_ < 0) return fail(std::string("socket: ") + std::strerror(errno));

    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = htonl(INADDR_ANY);
    local.sin_port = 0;
    if (::bind(client.fd_, reinterpret_cast<sockaddr*>(&local), sizeof(local)) < 0) {
        return fail(std::string("bind: ") + std::strerror(errno));
    }
    client.buffer_.resize(kMaxDatagram);
    return client;
}

bool UdpClient::send(std::string_view message) {
    std::string datagram(message);
    datagram.push_back('\0');
    const ssize_t n = ::sendto(fd_, datagram.data(), datagram.size(), 0,
                               reinterpret_cast<const sockaddr*>(&dest_), sizeof(dest_));
    if (n != static_cast<ssize_t>(datagram.size())) {
        last_error_ = std::string("sendto: ") + std::strerror(errno);
        return false;
    }
    return true;
}

UdpClient::Status UdpClient::receive(std::string& out, int timeout_ms) {
    pollfd pfd{fd_, POLLIN, 0};
    int rc = 0;
    do {
        rc = ::poll(&pfd, 1, timeout_ms);
    } while (rc < 0 && errno == EINTR);
    if (rc < 0) {
        last_error_ = std::string("poll: ") + std::strerror(errno);
        return Status::Error;
    }
    if (rc == 0) return Status::Timeout;

    sockaddr_in from{};
    socklen_t from_len = sizeof(from);
    const ssize_t n = ::recvfrom(fd_, buffer_.data(), buffer_.size(), 0,
                                 reinterpret_cast<sockaddr*>(&from), &from_len);
    if (n < 0) {
        last_error_ = std::string("recvfrom: ") + std::strerror(errno);
        return Status::Error;
    }
    // The server talks to us from the port it assigned at init: answer there.
    dest_ = from;
    std::size_t len = static_cast<std::size_t>(n);
    while (len > 0 && buffer_[len - 1] == '\0') --len;
    out.assign(buffer_.data(), len);
    return Status::Message;
}

std::uint16_t UdpClient::destinationPort() const {
    return ntohs(dest_.sin_port);
}

}  // namespace ss2d
