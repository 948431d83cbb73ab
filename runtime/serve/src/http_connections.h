#pragma once
// The live server's connections: no client, slow or idle, holds one of its threads for long.
// cpp-httplib gives each connection a thread of a fixed pool, and its own timeouts apply to each
// read: a client that sends a byte every few seconds, or leaves a kept-alive connection idle,
// would keep its thread, and a pool's worth of them would leave every other request unanswered.
// Here each connection is read through a stream with deadlines for the whole request (its line,
// headers and body) and the whole response, an idle connection is closed after a short
// keep-alive, responses go out without Nagle's delay (TCP_NODELAY: a response is written as its
// headers and then its body, and on loopback Nagle's algorithm held the body back until the
// client's delayed ACK, 40 ms), and the routes that wait (long polls, queued fits) take a slot of
// a bounded few, or are answered 503 at once.
#include <httplib.h>

#include <atomic>
#include <chrono>

namespace stylrun::live {

inline constexpr size_t kServerThreads = 32;
inline constexpr auto kKeepAlive = std::chrono::seconds(1);       // an idle connection is closed after this
inline constexpr auto kRequestDeadline = std::chrono::seconds(2);  // a whole request, from its first byte
inline constexpr auto kResponseDeadline = std::chrono::seconds(5);

class BoundedServer : public httplib::Server {
 public:
  BoundedServer();
  // The socket's backlog of connections not yet accepted, from cpp-httplib's 5 to 128: a burst of
  // connections is queued, not refused.
  void widen_backlog();

 private:
  bool process_and_close_socket(socket_t sock) override;
};

// At most `n` holders at once.
class Slots {
 public:
  explicit Slots(int n) : free_(n) {}
  bool take() {
    for (int f = free_.load(); f > 0;)
      if (free_.compare_exchange_weak(f, f - 1)) return true;
    return false;
  }
  void give() { ++free_; }

 private:
  std::atomic<int> free_;
};

// A slot held for a scope, or none when they are all taken.
class Slot {
 public:
  explicit Slot(Slots& s) : s_(s), held_(s.take()) {}
  ~Slot() {
    if (held_) s_.give();
  }
  Slot(const Slot&) = delete;
  explicit operator bool() const { return held_; }

 private:
  Slots& s_;
  bool held_;
};

}  // namespace stylrun::live
