// An LCM TCP hub speaking the protocol of LCM's own hub (lcm.lcm.TCPService, the tcpq provider's
// server): the same handshake and PUBLISH/SUBSCRIBE/UNSUBSCRIBE frames, so stock tcpq clients
// connect unchanged. Why a second hub: the Java hub writes every frame in several small writes
// on sockets without TCP_NODELAY, so on a connection that carries data both ways (a node that
// subscribes and publishes) Nagle's algorithm holds the rest of each frame until the peer's
// delayed ACK (40 ms and more): IMU -> cargo state took 100-180 ms through it
// (docs/performance.md). This hub sends each frame with one write on TCP_NODELAY sockets, listens
// on 127.0.0.1 only (the Java hub listens on every interface), and never blocks on a slow client:
// each client has its own output buffer (bounded; frames beyond it are dropped and counted).
//
//   holdwatch_lcm_hub [--port N]      (default 7700; SIGINT/SIGTERM stop it)
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <regex>
#include <string>
#include <vector>

namespace {

constexpr std::uint32_t kMagicServer = 0x287617fa;
constexpr std::uint32_t kMagicClient = 0x287617fb;
constexpr std::uint32_t kVersion = 0x0100;
constexpr std::uint32_t kPublish = 1, kSubscribe = 2, kUnsubscribe = 3;
constexpr std::uint32_t kMaxChannel = 1024;       // LCM allows 63; refuse garbage early
constexpr std::uint32_t kMaxPayload = 64u << 20;  // [bytes]
constexpr std::size_t kMaxBacklog = 64u << 20;    // per client output buffer [bytes]

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

void put_u32(std::string& out, std::uint32_t v) {
  const std::uint32_t n = htonl(v);
  out.append(reinterpret_cast<const char*>(&n), 4);
}

std::uint32_t get_u32(const std::string& in, std::size_t at) {
  std::uint32_t n;
  std::memcpy(&n, in.data() + at, 4);
  return ntohl(n);
}

struct Subscription {
  std::string pattern;
  std::regex re;
};

struct Client {
  int fd = -1;
  bool greeted = false;  // the client's magic and version were read
  std::string in, out;
  std::vector<Subscription> subs;
  std::uint64_t dropped = 0;  // frames not queued because the backlog was full
  bool closing = false;
};

// Writes what the socket takes now; false when the connection is gone.
bool flush(Client& c) {
  while (!c.out.empty()) {
    const ssize_t n = send(c.fd, c.out.data(), c.out.size(), MSG_NOSIGNAL);
    if (n > 0) {
      c.out.erase(0, static_cast<std::size_t>(n));
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      return true;
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      return false;
    }
  }
  return true;
}

class Hub {
 public:
  explicit Hub(int port) {
    listen_fd_ = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (listen_fd_ < 0) fail("socket");
    const int one = 1;
    setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);  // restart on the same port
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) fail("bind 127.0.0.1");
    if (listen(listen_fd_, 64) != 0) fail("listen");
  }
  ~Hub() {
    for (auto& c : clients_) close(c->fd);
    close(listen_fd_);
  }

  void run() {
    std::vector<pollfd> fds;
    while (!g_stop) {
      fds.clear();
      fds.push_back({listen_fd_, POLLIN, 0});
      for (auto& c : clients_) {
        fds.push_back({c->fd, static_cast<short>(POLLIN | (c->out.empty() ? 0 : POLLOUT)), 0});
      }
      if (poll(fds.data(), fds.size(), 500) < 0) {
        if (errno == EINTR) continue;
        fail("poll");
      }
      if (fds[0].revents & POLLIN) accept_all();
      // Clients accepted just now are not in fds: index by the count polled.
      const std::size_t polled = fds.size() - 1;
      for (std::size_t i = 0; i < polled; ++i) {
        Client& c = *clients_[i];
        const short ev = fds[i + 1].revents;
        if (ev & POLLOUT) c.closing = c.closing || !flush(c);
        if (ev & (POLLIN | POLLHUP | POLLERR)) read_from(c);
      }
      for (std::size_t i = 0; i < clients_.size();) {
        if (clients_[i]->closing) {
          close(clients_[i]->fd);
          clients_.erase(clients_.begin() + static_cast<std::ptrdiff_t>(i));
        } else {
          ++i;
        }
      }
    }
    std::fprintf(
        stderr, "holdwatch_lcm_hub: stopping, %llu frames relayed, %llu dropped (slow clients)\n",
        static_cast<unsigned long long>(relayed_), static_cast<unsigned long long>(dropped_));
  }

 private:
  [[noreturn]] static void fail(const char* what) {
    std::fprintf(stderr, "holdwatch_lcm_hub: %s: %s\n", what, std::strerror(errno));
    std::exit(1);
  }

  void accept_all() {
    for (;;) {
      const int fd = accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd < 0) return;
      const int one = 1;
      setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      auto c = std::make_unique<Client>();
      c->fd = fd;
      put_u32(c->out, kMagicServer);
      put_u32(c->out, kVersion);
      c->closing = !flush(*c);
      clients_.push_back(std::move(c));
    }
  }

  void read_from(Client& c) {
    char buf[65536];
    for (;;) {
      const ssize_t n = recv(c.fd, buf, sizeof buf, 0);
      if (n > 0) {
        c.in.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n == 0 || !(errno == EAGAIN || errno == EWOULDBLOCK)) c.closing = true;
      break;
    }
    parse(c);
  }

  // Consumes every complete frame in c.in.
  void parse(Client& c) {
    std::size_t at = 0;
    const std::string& in = c.in;
    auto have = [&](std::size_t n) { return in.size() - at >= n; };
    while (!c.closing) {
      if (!c.greeted) {
        if (!have(8)) break;
        if (get_u32(in, at) != kMagicClient) {
          std::fprintf(stderr, "holdwatch_lcm_hub: a client sent no LCM tcpq greeting: closed\n");
          c.closing = true;
          break;
        }
        at += 8;  // the client's protocol version is not checked, as in LCM's hub
        c.greeted = true;
        continue;
      }
      if (!have(8)) break;
      const std::uint32_t type = get_u32(in, at);
      const std::uint32_t channel_len = get_u32(in, at + 4);
      if ((type != kPublish && type != kSubscribe && type != kUnsubscribe) ||
          channel_len > kMaxChannel) {
        std::fprintf(stderr,
                     "holdwatch_lcm_hub: bad frame (type %u, channel length %u): client closed\n",
                     type, channel_len);
        c.closing = true;
        break;
      }
      if (!have(8 + channel_len)) break;
      const std::string channel = in.substr(at + 8, channel_len);
      if (type == kPublish) {
        if (!have(8 + channel_len + 4)) break;
        const std::uint32_t data_len = get_u32(in, at + 8 + channel_len);
        if (data_len > kMaxPayload) {
          std::fprintf(stderr,
                       "holdwatch_lcm_hub: message of %u bytes on '%s' refused: client closed\n",
                       data_len, channel.c_str());
          c.closing = true;
          break;
        }
        const std::size_t frame = 8 + channel_len + 4 + data_len;
        if (!have(frame)) break;
        relay(channel, in.data() + at, frame);
        at += frame;
      } else {
        at += 8 + channel_len;
        if (type == kSubscribe) {
          try {
            c.subs.push_back({channel, std::regex(channel, std::regex::ECMAScript)});
          } catch (const std::regex_error&) {
            std::fprintf(
                stderr,
                "holdwatch_lcm_hub: subscription '%s' is not a regular expression: ignored\n",
                channel.c_str());
          }
        } else {
          for (std::size_t i = 0; i < c.subs.size(); ++i) {
            if (c.subs[i].pattern == channel) {
              c.subs.erase(c.subs.begin() + static_cast<std::ptrdiff_t>(i));
              break;
            }
          }
        }
      }
    }
    c.in.erase(0, at);
  }

  // The frame as received is the frame to send (same layout both ways): once to each client
  // with a matching subscription (the whole channel must match, as Java's matches()).
  void relay(const std::string& channel, const char* frame, std::size_t size) {
    for (auto& d : clients_) {
      if (d->closing) continue;
      bool match = false;
      for (const Subscription& s : d->subs) {
        if (std::regex_match(channel, s.re)) {
          match = true;
          break;
        }
      }
      if (!match) continue;
      if (d->out.size() + size > kMaxBacklog) {
        ++d->dropped;
        ++dropped_;
        continue;
      }
      d->out.append(frame, size);
      d->closing = !flush(*d);
      ++relayed_;
    }
  }

  int listen_fd_ = -1;
  std::vector<std::unique_ptr<Client>> clients_;
  std::uint64_t relayed_ = 0, dropped_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  int port = 7700;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--port" && i + 1 < argc) {
      port = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: holdwatch_lcm_hub [--port N]   (listens on 127.0.0.1)\n");
      return a == "--help" || a == "-h" ? 0 : 1;
    }
  }
  if (port <= 0 || port > 65535) {
    std::fprintf(stderr, "holdwatch_lcm_hub: --port must be 1..65535\n");
    return 1;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  Hub hub(port);
  std::fprintf(stderr, "holdwatch_lcm_hub: listening on 127.0.0.1:%d\n", port);
  hub.run();
  return 0;
}
