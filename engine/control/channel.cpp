#include "control/channel.h"

#include "core/error.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <thread>

namespace facestyler::control {

namespace {

using Clock = std::chrono::steady_clock;

[[noreturn]] void refuse(const std::string& spec, const std::string& why) {
  throw Error(ErrorKind::InvalidInput, "control channel '" + spec + "': " + why);
}

void setNonBlocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

std::string makeToken() {
  std::random_device random;
  std::string token;
  constexpr char kHex[] = "0123456789abcdef";
  for (int i = 0; i < 32; ++i) token += kHex[random() % 16];
  return token;
}

bool sameToken(const std::string& a, const std::string& b) {  // in time independent of where they differ
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ (i < b.size() ? b[i] : 0));
  return diff == 0;
}

struct Client {
  int in = -1, out = -1;
  bool socket = true;
  std::string partial;
  bool discarding = false;  // inside a line over kMaxLine: dropped up to its newline
  bool authed = false;
  int authFailures = 0;
  double tokens = 0;
  Clock::time_point refilled = Clock::now();
  std::string outbox;       // guarded by State::mutex
  bool closing = false;     // to be dropped: it left (written by the poll thread, under State::mutex)
  bool overflowed = false;  // to be dropped: it does not read what it is sent (under State::mutex)
  bool inputDone = false;   // standard input closed: its events still go to standard output
};

}  // namespace

struct Channel::State {
  ChannelOptions options;
  enum class Kind { Stdin, Unix, Tcp } kind = Kind::Stdin;
  std::string unixPath, token, tokenPath, address;
  int listener = -1;
  int wake[2] = {-1, -1};
  std::thread thread;
  std::atomic<bool> stop{false}, inputClosed{false};
  std::mutex mutex;  // inbox, clients' outboxes, the client map's membership
  std::vector<Incoming> inbox;
  std::map<int, Client> clients;
  int nextClient = 1;

  void note(const std::string& n) const {
    if (options.note) options.note(n);
  }
  void wakeUp() const {
    const char c = 1;
    [[maybe_unused]] const ssize_t w = ::write(wake[1], &c, 1);
  }
  void queue(Client& c, const std::string& line) {  // under mutex
    if (c.closing || c.overflowed) return;
    if (c.outbox.size() + line.size() + 1 > options.maxOutbox) {
      c.overflowed = true;
      return;
    }
    c.outbox += line;
    c.outbox += '\n';
  }
  void close(Client& c) {
    std::lock_guard lock(mutex);
    c.closing = true;
  }
  void reply(Client& c, const std::string& line) {
    std::lock_guard lock(mutex);
    queue(c, line);
  }

  void handle(int id, Client& c, std::string_view line) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) return;
    const auto now = Clock::now();
    const double burst = 2.0 * options.messagesPerSecond;
    c.tokens =
        std::min(burst, c.tokens + std::chrono::duration<double>(now - c.refilled).count() * options.messagesPerSecond);
    c.refilled = now;
    Parsed parsed = parseLine(line);
    if (c.tokens < 1.0) {
      reply(c, errorEvent(parsed.id, "too many messages: at most " + std::to_string(int(options.messagesPerSecond)) +
                                         " a second; this one was dropped"));
      return;
    }
    c.tokens -= 1.0;
    if (!parsed.message) {
      std::lock_guard lock(mutex);
      inbox.push_back({id, std::nullopt, parsed.id, parsed.error});
      return;
    }
    const Message& m = *parsed.message;
    if (m.op == Op::Auth) {
      if (kind != Kind::Tcp || c.authed) {
        reply(c, event("ok", m.id));
      } else if (sameToken(m.token, token)) {
        c.authed = true;
        reply(c, event("ok", m.id));
      } else {
        reply(c, errorEvent(m.id, "auth: wrong token"));
        if (++c.authFailures >= 3) close(c);
      }
      return;
    }
    if (kind == Kind::Tcp && !c.authed) {
      reply(c, errorEvent(m.id,
                          "authenticate first: {\"id\": 1, \"op\": \"auth\", \"token\": \"...\"} (the token is "
                          "in " +
                              tokenPath + ")"));
      return;
    }
    std::lock_guard lock(mutex);
    inbox.push_back({id, std::move(parsed.message), parsed.id, {}});
  }

  void read(int id, Client& c) {
    char buffer[16384];
    const ssize_t n = ::read(c.in, buffer, sizeof buffer);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
      if (c.socket) {
        close(c);
      } else {
        c.inputDone = true;
        inputClosed = true;
      }
      return;
    }
    if (n < 0) return;
    std::string_view bytes(buffer, size_t(n));
    while (!bytes.empty()) {
      const size_t newline = bytes.find('\n');
      const std::string_view piece = bytes.substr(0, newline);
      if (!c.discarding) {
        if (c.partial.size() + piece.size() > kMaxLine) {
          c.discarding = true;
          c.partial.clear();
        } else {
          c.partial.append(piece);
        }
      }
      if (newline == std::string_view::npos) break;
      if (c.discarding) {
        std::lock_guard lock(mutex);
        inbox.push_back({id, std::nullopt, "null", "a line over " + std::to_string(kMaxLine) + " bytes was dropped"});
        c.discarding = false;
      } else {
        const std::string line = std::move(c.partial);
        c.partial.clear();
        handle(id, c, line);
      }
      bytes.remove_prefix(newline + 1);
    }
  }

  void write(Client& c) {
    std::string pending;
    {
      std::lock_guard lock(mutex);
      pending.swap(c.outbox);
    }
    size_t done = 0;
    while (done < pending.size()) {
      const ssize_t w = put(c, pending.data() + done, pending.size() - done);
      if (w < 0) {
        if (errno == EINTR) continue;
        if (errno != EAGAIN) {  // it is gone: what it was sent goes nowhere
          close(c);
          return;
        }
        break;
      }
      done += size_t(w);
    }
    if (done < pending.size()) {
      std::lock_guard lock(mutex);
      c.outbox.insert(0, pending, done, std::string::npos);
    }
  }

  // A socket never raises SIGPIPE (MSG_NOSIGNAL); standard output's is blocked
  // in the poll thread, so a reader that went away is an EPIPE there too.
  static ssize_t put(const Client& c, const char* data, size_t size) {
    return c.socket ? ::send(c.out, data, size, MSG_NOSIGNAL) : ::write(c.out, data, size);
  }

  void accept() {
    const int fd = ::accept(listener, nullptr, nullptr);
    if (fd < 0) return;
    setNonBlocking(fd);
    std::lock_guard lock(mutex);
    if (int(clients.size()) >= options.maxClients) {
      const std::string full =
          errorEvent("null", "too many clients: at most " + std::to_string(options.maxClients)) + "\n";
      [[maybe_unused]] const ssize_t w = ::send(fd, full.data(), full.size(), MSG_NOSIGNAL);
      ::close(fd);
      return;
    }
    Client c;
    c.in = c.out = fd;
    c.tokens = 2.0 * options.messagesPerSecond;
    const int id = nextClient++;
    clients.emplace(id, std::move(c));
    note("control: client " + std::to_string(id) + " connected");
  }

  // Standard input and output: the one client, from the start.
  void openStdin() {
    kind = Kind::Stdin;
    Client c;
    c.in = 0;
    c.out = 1;
    c.socket = false;
    c.tokens = 2.0 * options.messagesPerSecond;
    clients.emplace(nextClient++, std::move(c));
    address = "stdin";
  }

  // A Unix socket at `path`, made 0600; a stale one is replaced, a live one refused.
  void listenUnix(const std::string& path) {
    const std::string& spec = options.spec;
    kind = Kind::Unix;
    unixPath = path;
    sockaddr_un a{};
    if (unixPath.empty() || unixPath.size() >= sizeof a.sun_path)
      refuse(spec, "a socket path of 1 to " + std::to_string(sizeof a.sun_path - 1) + " bytes");
    a.sun_family = AF_UNIX;
    std::memcpy(a.sun_path, unixPath.c_str(), unixPath.size() + 1);
    std::error_code ec;
    if (std::filesystem::is_socket(unixPath, ec)) {  // a stale one is replaced; a live one is in use
      const int probe = ::socket(AF_UNIX, SOCK_STREAM, 0);
      const bool live = ::connect(probe, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
      ::close(probe);
      if (live) refuse(spec, "another program listens there");
      std::filesystem::remove(unixPath, ec);
    } else if (std::filesystem::exists(unixPath, ec)) {
      refuse(spec, "a file that is not a socket is there");
    }
    listener = ::socket(AF_UNIX, SOCK_STREAM, 0);
    const mode_t old = ::umask(0177);  // the socket is made 0600
    const int bound = ::bind(listener, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    ::umask(old);
    if (bound != 0) {
      ::close(listener);
      refuse(spec, std::string("cannot listen there: ") + std::strerror(errno));
    }
    // Listening at once: the path appears at bind(2), and a client that sees it
    // must not be refused (it was, now and then, while the mode was set first).
    ::listen(listener, 16);
    ::chmod(unixPath.c_str(), 0600);
    address = spec;
  }

  // A TCP socket at `hostPort` (HOST:PORT, loopback unless remote clients are
  // allowed); returns the port it got (0 asks for any).
  int listenTcp(const std::string& hostPort) {
    const std::string& spec = options.spec;
    kind = Kind::Tcp;
    const size_t colon = hostPort.rfind(':');
    if (colon == std::string::npos) refuse(spec, "give tcp:HOST:PORT, for example tcp:127.0.0.1:7070");
    std::string host = hostPort.substr(0, colon);
    const std::string port = hostPort.substr(colon + 1);
    if (!host.empty() && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end || p < 0 || p > 65535) refuse(spec, "the port must be 0..65535");
    addrinfo hints{};
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_NUMERICSERV;
    addrinfo* found = nullptr;
    if (::getaddrinfo(host.c_str(), port.c_str(), &hints, &found) != 0 || !found)
      refuse(spec, "unknown host '" + host + "'");
    std::unique_ptr<addrinfo, decltype(&::freeaddrinfo)> list(found, ::freeaddrinfo);
    const addrinfo* ai = found;
    const bool loopback = (ai->ai_family == AF_INET &&
                           (ntohl(reinterpret_cast<const sockaddr_in*>(ai->ai_addr)->sin_addr.s_addr) >> 24) == 127) ||
                          (ai->ai_family == AF_INET6 &&
                           IN6_IS_ADDR_LOOPBACK(&reinterpret_cast<const sockaddr_in6*>(ai->ai_addr)->sin6_addr));
    if (!loopback && !options.allowRemote)
      refuse(spec, "listens only on a loopback address (127.0.0.1, ::1) unless remote clients are allowed");
    listener = ::socket(ai->ai_family, SOCK_STREAM, 0);
    const int yes = 1;
    ::setsockopt(listener, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (::bind(listener, ai->ai_addr, ai->ai_addrlen) != 0) {
      const int e = errno;
      ::close(listener);
      refuse(spec, std::string("cannot listen there: ") + std::strerror(e));
    }
    sockaddr_storage bound{};
    socklen_t length = sizeof bound;
    ::getsockname(listener, reinterpret_cast<sockaddr*>(&bound), &length);
    const int actual = ntohs(bound.ss_family == AF_INET ? reinterpret_cast<sockaddr_in*>(&bound)->sin_port
                                                        : reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port);
    address = "tcp:" + (ai->ai_family == AF_INET6 ? "[" + host + "]" : host) + ":" + std::to_string(actual);
    return actual;
  }

  // The TCP clients' token: the given file's, or a new one written there
  // (0600; by default in $XDG_RUNTIME_DIR, named by the port).
  void loadToken(int port) {
    const std::string& spec = options.spec;
    tokenPath = options.tokenFile;
    if (tokenPath.empty()) {
      const char* runtime = std::getenv("XDG_RUNTIME_DIR");
      tokenPath = std::string(runtime && *runtime ? runtime : "/tmp") + "/facestyler-control-" + std::to_string(port) +
                  ".token";
    }
    std::error_code ec;
    if (!options.tokenFile.empty() && std::filesystem::is_regular_file(tokenPath, ec)) {
      std::ifstream in(tokenPath);
      std::getline(in, token);
      while (!token.empty() && std::isspace(static_cast<unsigned char>(token.back()))) token.pop_back();
      if (token.size() < 16) refuse(spec, tokenPath + ": a token of at least 16 characters");
      return;
    }
    token = makeToken();
    const std::string tmp = tokenPath + ".tmp-" + std::to_string(::getpid());
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    const std::string text = token + "\n";
    if (fd < 0 || ::write(fd, text.data(), text.size()) != ssize_t(text.size()) || ::close(fd) != 0 ||
        ::rename(tmp.c_str(), tokenPath.c_str()) != 0) {
      ::unlink(tmp.c_str());
      ::close(listener);
      refuse(spec, tokenPath + ": cannot write the token");
    }
  }

  void loop() {
    sigset_t pipe;
    sigemptyset(&pipe);
    sigaddset(&pipe, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe, nullptr);
    while (!stop) {
      std::vector<pollfd> fds{{wake[0], POLLIN, 0}};
      std::vector<int> ids{0};
      if (listener >= 0) fds.push_back({listener, POLLIN, 0}), ids.push_back(-1);
      {
        std::lock_guard lock(mutex);
        for (auto& [id, c] : clients) {
          const bool reading = !c.closing && !c.inputDone, writing = !c.outbox.empty();
          if (reading && writing && c.out == c.in) {
            fds.push_back({c.in, POLLIN | POLLOUT, 0}), ids.push_back(id);
            continue;
          }
          if (reading) fds.push_back({c.in, POLLIN, 0}), ids.push_back(id);
          if (writing) fds.push_back({c.out, POLLOUT, 0}), ids.push_back(id);
        }
      }
      if (::poll(fds.data(), nfds_t(fds.size()), 200) < 0 && errno != EINTR) break;
      for (size_t k = 0; k < fds.size(); ++k) {
        if (!fds[k].revents) continue;
        if (ids[k] == 0) {
          char drain[64];
          while (::read(wake[0], drain, sizeof drain) > 0) {
          }
        } else if (ids[k] == -1) {
          accept();
        } else {
          Client* c = nullptr;
          {
            std::lock_guard lock(mutex);
            const auto it = clients.find(ids[k]);
            if (it != clients.end()) c = &it->second;
          }
          if (!c) continue;
          if (fds[k].revents & POLLOUT) write(*c);
          if (fds[k].fd == c->in && !c->closing && !c->inputDone && (fds[k].revents & (POLLIN | POLLHUP | POLLERR)))
            read(ids[k], *c);
          if (fds[k].fd == c->out && (fds[k].revents & (POLLHUP | POLLERR)) && !(fds[k].revents & POLLOUT)) close(*c);
        }
      }
      std::lock_guard lock(mutex);
      for (auto it = clients.begin(); it != clients.end();) {
        Client& c = it->second;
        // A socket goes once what it was sent is written (or it reads nothing); standard
        // output stays open for the events after standard input closed.
        if (c.socket &&
            (c.overflowed || (c.closing && (c.outbox.empty() || c.outbox.size() > options.maxOutbox / 2)))) {
          ::close(c.in);
          note("control: client " + std::to_string(it->first) + " left");
          it = clients.erase(it);
        } else {
          ++it;
        }
      }
    }
  }
};

Channel::Channel(ChannelOptions options) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.options = std::move(options);
  const std::string& spec = s.options.spec;
  if (::pipe(s.wake) != 0) refuse(spec, "cannot make a pipe");
  setNonBlocking(s.wake[0]);
  setNonBlocking(s.wake[1]);
  if (spec == "stdin") {
    s.openStdin();
  } else if (spec.rfind("unix:", 0) == 0) {
    s.listenUnix(spec.substr(5));
  } else if (spec.rfind("tcp:", 0) == 0) {
    s.loadToken(s.listenTcp(spec.substr(4)));
  } else {
    refuse(spec, "give stdin, unix:PATH or tcp:127.0.0.1:PORT");
  }
  if (s.listener >= 0) {
    setNonBlocking(s.listener);
    ::listen(s.listener, 16);
  }
  s.thread = std::thread([&s] { s.loop(); });
  s.note("control: listening on " + s.address + (s.kind == State::Kind::Tcp ? " (token in " + s.tokenPath + ")" : ""));
}

Channel::~Channel() {
  State& s = *state_;
  s.stop = true;
  s.wakeUp();
  if (s.thread.joinable()) s.thread.join();
  // What is left, written now, on a thread of its own (so SIGPIPE can stay blocked there).
  std::thread([&s] {
    sigset_t pipe;
    sigemptyset(&pipe);
    sigaddset(&pipe, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe, nullptr);
    for (auto& [id, c] : s.clients) {
      size_t done = 0;
      while (done < c.outbox.size()) {
        const ssize_t w = State::put(c, c.outbox.data() + done, c.outbox.size() - done);
        if (w <= 0) break;
        done += size_t(w);
      }
      if (c.socket) ::close(c.in);
    }
  }).join();
  if (s.listener >= 0) ::close(s.listener);
  if (!s.unixPath.empty()) ::unlink(s.unixPath.c_str());
  ::close(s.wake[0]);
  ::close(s.wake[1]);
}

std::vector<Incoming> Channel::take() {
  std::lock_guard lock(state_->mutex);
  std::vector<Incoming> out;
  out.swap(state_->inbox);
  return out;
}

void Channel::send(int client, const std::string& line) {
  {
    std::lock_guard lock(state_->mutex);
    const auto it = state_->clients.find(client);
    if (it == state_->clients.end()) return;
    state_->queue(it->second, line);
  }
  state_->wakeUp();
}

bool Channel::inputClosed() const { return state_->inputClosed; }

}  // namespace facestyler::control
