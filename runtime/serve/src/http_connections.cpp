#include "http_connections.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>

namespace stylrun::live {
namespace {

using Clock = std::chrono::steady_clock;
constexpr size_t kRequestsPerConnection = 100;

int ms_until(Clock::time_point t) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(t - Clock::now()).count();
  return left > 0 ? static_cast<int>(left) : 0;
}

bool wait_for(int sock, short events, Clock::time_point until) {
  for (;;) {
    pollfd p{sock, events, 0};
    const int n = poll(&p, 1, ms_until(until));
    if (n < 0 && errno == EINTR) continue;
    return n > 0;
  }
}

void address(int sock, bool peer, std::string& ip, int& port) {
  sockaddr_storage a{};
  socklen_t len = sizeof a;
  if ((peer ? getpeername(sock, reinterpret_cast<sockaddr*>(&a), &len) : getsockname(sock, reinterpret_cast<sockaddr*>(&a), &len)) != 0 ||
      a.ss_family != AF_INET)
    return;
  const auto* in = reinterpret_cast<const sockaddr_in*>(&a);
  char text[INET_ADDRSTRLEN];
  if (inet_ntop(AF_INET, &in->sin_addr, text, sizeof text)) ip = text;
  port = ntohs(in->sin_port);
}

// A connection's socket, read and written within the deadlines of the request and response under
// way (cpp-httplib reads a request's line a byte at a time: reads are buffered).
class DeadlineStream : public httplib::Stream {
 public:
  explicit DeadlineStream(int sock) : sock_(sock) {}

  void start_request() {
    read_until_ = Clock::now() + kRequestDeadline;
    write_until_.reset();
  }
  bool has_buffered() const { return begin_ < end_; }

  bool is_readable() const override { return has_buffered() || wait_for(sock_, POLLIN, read_until_); }
  bool is_writable() const override { return wait_for(sock_, POLLOUT, write_deadline()); }

  ssize_t read(char* ptr, size_t size) override {
    if (!has_buffered()) {
      if (!wait_for(sock_, POLLIN, read_until_)) return -1;
      ssize_t n;
      while ((n = recv(sock_, buffer_, sizeof buffer_, MSG_DONTWAIT)) < 0 && errno == EINTR) {
      }
      if (n <= 0) return n;
      begin_ = 0;
      end_ = static_cast<size_t>(n);
    }
    const size_t k = std::min(size, end_ - begin_);
    std::memcpy(ptr, buffer_ + begin_, k);
    begin_ += k;
    return static_cast<ssize_t>(k);
  }

  ssize_t write(const char* ptr, size_t size) override {
    const Clock::time_point until = write_deadline();
    size_t done = 0;
    while (done < size) {
      const ssize_t n = send(sock_, ptr + done, size - done, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n > 0) done += static_cast<size_t>(n);
      else if (n < 0 && errno == EINTR) continue;
      else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
        if (!wait_for(sock_, POLLOUT, until)) return -1;  // a client that does not read
      } else return -1;
    }
    return static_cast<ssize_t>(done);
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override { address(sock_, true, ip, port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { address(sock_, false, ip, port); }
  socket_t socket() const override { return sock_; }

 private:
  // The response's clock starts at its first write (a long poll waits before it writes).
  Clock::time_point write_deadline() const {
    if (!write_until_) write_until_ = Clock::now() + kResponseDeadline;
    return *write_until_;
  }

  int sock_;
  Clock::time_point read_until_ = Clock::now() + kRequestDeadline;
  mutable std::optional<Clock::time_point> write_until_;
  char buffer_[4096];
  size_t begin_ = 0, end_ = 0;
};

}  // namespace

BoundedServer::BoundedServer() {
  new_task_queue = [] { return new httplib::ThreadPool(kServerThreads); };
  set_tcp_nodelay(true);
  // What the Keep-Alive header says; process_and_close_socket does it.
  set_keep_alive_timeout(std::chrono::duration_cast<std::chrono::seconds>(kKeepAlive).count());
  set_keep_alive_max_count(kRequestsPerConnection);
}

void BoundedServer::widen_backlog() {
  if (svr_sock_ != INVALID_SOCKET) ::listen(svr_sock_, 128);
}

bool BoundedServer::process_and_close_socket(socket_t sock) {
  const int one = 1;
  setsockopt(sock, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  DeadlineStream stream(sock);
  for (size_t left = kRequestsPerConnection; left > 0 && svr_sock_ != INVALID_SOCKET; --left) {
    // Kept alive, in slices, so that a server being stopped does not wait for it.
    const Clock::time_point idle_until = Clock::now() + kKeepAlive;
    bool ready = stream.has_buffered();
    while (!ready && svr_sock_ != INVALID_SOCKET && Clock::now() < idle_until)
      ready = wait_for(sock, POLLIN, std::min(idle_until, Clock::now() + std::chrono::milliseconds(100)));
    if (!ready) break;
    stream.start_request();
    bool closed = false;
    if (!process_request(stream, left == 1, closed, nullptr) || closed) break;
  }
  shutdown(sock, SHUT_RDWR);
  close(sock);
  return true;
}

}  // namespace stylrun::live
