#include "agent/transport.h"

namespace ss2d {

bool UdpTransport::send(std::string_view datagram) {
    return client_.send(datagram);
}

Incoming UdpTransport::receive(int timeout_ms) {
    Incoming in;
    switch (client_.receive(in.text, timeout_ms)) {
        case UdpClient::Status::Message:
            in.kind = Incoming::Kind::Message;
            break;
        case UdpClient::Status::Timeout:
            in.kind = Incoming::Kind::Timeout;
            break;
        case UdpClient::Status::Error:
            in.kind = Incoming::Kind::Closed;
            in.text = client_.lastError();
            break;
    }
    return in;
}

std::string UdpTransport::describe() const {
    return "udp (server port " + std::to_string(client_.destinationPort()) + ")";
}

RecordingTransport::RecordingTransport(std::unique_ptr<Transport> inner,
                                       std::unique_ptr<OfflineLogWriter> writer,
                                       std::function<int()> cycle)
    : inner_(std::move(inner)), writer_(std::move(writer)), cycle_(std::move(cycle)) {}

bool RecordingTransport::send(std::string_view datagram) {
    writer_->sent(cycle_(), datagram);
    return inner_->send(datagram);
}

Incoming RecordingTransport::receive(int timeout_ms) {
    Incoming in = inner_->receive(timeout_ms);
    if (in.kind == Incoming::Kind::Message) {
        writer_->received(cycle_(), in.text);
    } else if (in.kind == Incoming::Kind::Timeout) {
        writer_->timeout(cycle_());
    }
    return in;
}

std::unique_ptr<ReplayTransport> ReplayTransport::open(const std::string& path,
                                                       std::string* error) {
    std::string why;
    auto events = readOfflineLog(path, &why);
    if (!events) {
        if (error) *error = "cannot read offline log '" + path + "': " + why;
        return nullptr;
    }
    std::unique_ptr<ReplayTransport> t(new ReplayTransport());
    t->path_ = path;
    t->events_ = std::move(*events);
    return t;
}

bool ReplayTransport::send(std::string_view datagram) {
    ++sent_;
    const int now = cycle_();
    if (output_) output_->sent(now, datagram);
    while (next_out_ < events_.size() && events_[next_out_].kind != 's') ++next_out_;
    if (next_out_ >= events_.size()) {
        mismatches_.push_back({now, {}, std::string(datagram)});
        return true;
    }
    const OfflineEvent& expected = events_[next_out_++];
    if (expected.text != datagram || expected.cycle != now) {
        mismatches_.push_back({expected.cycle, expected.text, std::string(datagram)});
    }
    return true;
}

Incoming ReplayTransport::receive(int /*timeout_ms*/) {
    while (next_in_ < events_.size()) {
        const OfflineEvent& e = events_[next_in_++];
        if (e.kind == 'r') {
            if (output_) output_->received(cycle_(), e.text);
            return {Incoming::Kind::Message, e.text};
        }
        if (e.kind == 'w') {
            if (output_) output_->timeout(cycle_());
            return {Incoming::Kind::Timeout, {}};
        }
    }
    return {Incoming::Kind::Closed, "end of offline log"};
}

void ReplayTransport::finish() {
    for (; next_out_ < events_.size(); ++next_out_) {
        const OfflineEvent& e = events_[next_out_];
        if (e.kind == 's') mismatches_.push_back({e.cycle, e.text, {}});
    }
}

}  // namespace ss2d
