#pragma once

#include <string>

namespace ss2d {

// The commands of one cycle, composed into one datagram. The server executes at most one body
// command (dash, turn, kick, tackle, catch, move) per cycle, so setting it again replaces it;
// the other slots can each be used once per cycle alongside it.
class CommandBuffer {
  public:
    void setBody(std::string c) { body_ = std::move(c); }
    void setNeck(std::string c) { neck_ = std::move(c); }
    void setView(std::string c) { view_ = std::move(c); }
    void setFocus(std::string c) { focus_ = std::move(c); }
    void setPoint(std::string c) { point_ = std::move(c); }
    void setAttention(std::string c) { attention_ = std::move(c); }
    void setSay(std::string c) { say_ = std::move(c); }

    const std::string& body() const { return body_; }
    const std::string& neck() const { return neck_; }
    const std::string& view() const { return view_; }
    const std::string& say() const { return say_; }

    // Fixed order, so the same decisions give the same bytes.
    std::string compose() const {
        return body_ + neck_ + view_ + focus_ + point_ + attention_ + say_;
    }
    bool empty() const { return compose().empty(); }
    void clear() { *this = CommandBuffer(); }

  private:
    std::string body_, neck_, view_, focus_, point_, attention_, say_;
};

}  // namespace ss2d
