#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "net/udp_client.h"
#include "protocol/offline_log.h"

namespace ss2d {

// What the agent's loop gets from the outside world: a server message, a time-out (no message
// within the wait asked for), or the end of input (replay finished, socket failed).
struct Incoming {
    enum class Kind { Message, Timeout, Closed };
    Kind kind = Kind::Closed;
    std::string text;
};

// The one seam between the decision loop and the network. The live client, the offline
// replay and the recorder all sit behind it, so replay runs exactly the code that played.
class Transport {
  public:
    virtual ~Transport() = default;
    virtual bool send(std::string_view datagram) = 0;
    virtual Incoming receive(int timeout_ms) = 0;
    virtual std::string describe() const = 0;
};

class UdpTransport final : public Transport {
  public:
    explicit UdpTransport(UdpClient client) : client_(std::move(client)) {}
    bool send(std::string_view datagram) override;
    Incoming receive(int timeout_ms) override;
    std::string describe() const override;

  private:
    UdpClient client_;
};

// Writes every received message, time-out and sent datagram to an offline log, stamped with
// the cycle the agent believes it is in (asked through `cycle`).
class RecordingTransport final : public Transport {
  public:
    RecordingTransport(std::unique_ptr<Transport> inner, std::unique_ptr<OfflineLogWriter> writer,
                       std::function<int()> cycle);
    bool send(std::string_view datagram) override;
    Incoming receive(int timeout_ms) override;
    std::string describe() const override { return inner_->describe() + " (recording)"; }

  private:
    std::unique_ptr<Transport> inner_;
    std::unique_ptr<OfflineLogWriter> writer_;
    std::function<int()> cycle_;
};

// Replays an offline log: receive() hands back the recorded messages and time-outs in order,
// send() checks each datagram against the one recorded live (cycle and bytes).
class ReplayTransport final : public Transport {
  public:
    struct Mismatch {
        int cycle = 0;
        std::string expected;  // empty: the live agent sent nothing more
        std::string actual;    // empty: the replay sent nothing where live did
    };

    static std::unique_ptr<ReplayTransport> open(const std::string& path, std::string* error);

    bool send(std::string_view datagram) override;
    Incoming receive(int timeout_ms) override;
    std::string describe() const override { return "offline replay of " + path_; }

    // Call after the loop ends: recorded sends never reproduced count as mismatches.
    void finish();
    const std::vector<Mismatch>& mismatches() const { return mismatches_; }
    std::size_t sentCount() const { return sent_; }
    // Optional: everything the replay sends also goes here, in the offline log format.
    void setOutput(std::unique_ptr<OfflineLogWriter> out) { output_ = std::move(out); }
    // The agent's own cycle, compared with the stamp of each recorded send.
    void setCycleSource(std::function<int()> cycle) { cycle_ = std::move(cycle); }

  private:
    ReplayTransport() = default;

    std::string path_;
    std::vector<OfflineEvent> events_;
    std::size_t next_in_ = 0;   // next r/w event
    std::size_t next_out_ = 0;  // next s event
    std::size_t sent_ = 0;
    std::function<int()> cycle_ = [] { return 0; };
    std::vector<Mismatch> mismatches_;
    std::unique_ptr<OfflineLogWriter> output_;
};

}  // namespace ss2d
