// Sending URScript to a UR controller's secondary interface over TCP, with timeouts.
#include "tcc/runtime/ur_backend.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "tcc/support/strings.h"

namespace tcc::runtime {

namespace {

class Socket {
 public:
  ~Socket() {
    if (fd_ >= 0) close(fd_);
  }
  int fd_ = -1;
};

int Millis(double seconds) { return static_cast<int>(seconds * 1000 + 0.5); }

// Waits for \p events; false on timeout, with errno-like text in *error.
bool Wait(int fd, short events, double seconds, std::string* error) {
  pollfd p{fd, events, 0};
  while (true) {
    int n = poll(&p, 1, Millis(seconds));
    if (n > 0) return true;
    if (n == 0) {
      *error = "timed out";
      return false;
    }
    if (errno != EINTR) {
      *error = std::strerror(errno);
      return false;
    }
  }
}

class UrBackend : public Backend {
 public:
  UrBackend(UrTarget target, std::string program, std::string name, UrOptions options)
      : target_(std::move(target)),
        program_(std::move(program)),
        name_(std::move(name)),
        options_(options) {}

  std::string name() const override { return "ur"; }
  bool runs_programs() const override { return true; }
  ProgramResult RunProgram() override;

  BeginResult Begin(const Activity&) override {
    return BeginResult::Rejected("the UR backend runs whole programs");
  }
  StepResult Step() override { return StepResult::Running(); }
  void BeginStop() override {}
  bool stopped() const override { return true; }
  const Sensors& sensors() const override { return sensors_; }
  double dt() const override { return 0.008; }  // the controller's 125 Hz
  void Inject(FaultKind) override {}
  void ClearFaults() override {}
  std::optional<model::Pose> PartPose(std::string_view) const override { return std::nullopt; }
  std::optional<model::Pose> recognized() const override { return std::nullopt; }

 private:
  std::string Where() const { return target_.host + ":" + std::to_string(target_.port); }
  bool Connect(Socket* s, std::string* error);
  bool AwaitState(const Socket& s, std::string* error);
  bool Send(const Socket& s, std::string* error);

  UrTarget target_;
  std::string program_, name_;
  UrOptions options_;
  Sensors sensors_;
};

bool UrBackend::Connect(Socket* s, std::string* error) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  int rc = getaddrinfo(target_.host.c_str(), std::to_string(target_.port).c_str(), &hints, &found);
  if (rc != 0) {
    *error = "cannot resolve " + Quote(target_.host) + ": " + gai_strerror(rc);
    return false;
  }
  std::string last = "no address";
  for (addrinfo* a = found; a; a = a->ai_next) {
    Socket candidate;
    candidate.fd_ =
        socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
    if (candidate.fd_ < 0) {
      last = std::strerror(errno);
      continue;
    }
    if (connect(candidate.fd_, a->ai_addr, a->ai_addrlen) != 0) {
      if (errno != EINPROGRESS) {
        last = std::strerror(errno);
        continue;
      }
      std::string why;
      if (!Wait(candidate.fd_, POLLOUT, options_.connect_timeout, &why)) {
        last = why == "timed out" ? "timed out after " + FormatDouble(options_.connect_timeout) +
                                        " s (--connect-timeout)"
                                  : why;
        continue;
      }
      int so_error = 0;
      socklen_t len = sizeof so_error;
      getsockopt(candidate.fd_, SOL_SOCKET, SO_ERROR, &so_error, &len);
      if (so_error != 0) {
        last = std::strerror(so_error);
        continue;
      }
    }
    s->fd_ = candidate.fd_;
    candidate.fd_ = -1;
    freeaddrinfo(found);
    return true;
  }
  freeaddrinfo(found);
  *error = "cannot connect to " + Where() + ": " + last;
  return false;
}

// The secondary interface streams robot state packets (4-byte big-endian length, 1-byte
// type) from the moment a client connects; the first one proves it is a UR controller.
bool UrBackend::AwaitState(const Socket& s, std::string* error) {
  unsigned char header[5];
  size_t have = 0;
  while (have < sizeof header) {
    std::string why;
    if (!Wait(s.fd_, POLLIN, options_.io_timeout, &why)) {
      *error = why == "timed out" ? "no robot state from " + Where() + " within " +
                                        FormatDouble(options_.io_timeout) +
                                        " s (--io-timeout); is it a UR secondary interface?"
                                  : "reading from " + Where() + ": " + why;
      return false;
    }
    ssize_t n = recv(s.fd_, header + have, sizeof header - have, 0);
    if (n == 0) {
      *error = Where() + " closed the connection before sending robot state";
      return false;
    }
    if (n < 0) {
      if (errno == EAGAIN || errno == EINTR) continue;
      *error = "reading from " + Where() + ": " + std::strerror(errno);
      return false;
    }
    have += static_cast<size_t>(n);
  }
  uint32_t length = (uint32_t{header[0]} << 24) | (uint32_t{header[1]} << 16) |
                    (uint32_t{header[2]} << 8) | header[3];
  if (length < 5 || length > (1u << 20)) {
    *error = Where() + " does not speak the UR secondary protocol (a packet of " +
             std::to_string(length) + " bytes)";
    return false;
  }
  return true;
}

bool UrBackend::Send(const Socket& s, std::string* error) {
  size_t sent = 0;
  while (sent < program_.size()) {
    std::string why;
    if (!Wait(s.fd_, POLLOUT, options_.io_timeout, &why)) {
      *error = "sending to " + Where() + ": " +
               (why == "timed out"
                    ? "timed out after " + FormatDouble(options_.io_timeout) + " s (--io-timeout)"
                    : why);
      return false;
    }
    ssize_t n = send(s.fd_, program_.data() + sent, program_.size() - sent, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EAGAIN || errno == EINTR) continue;
      *error = "sending to " + Where() + ": " + std::strerror(errno);
      return false;
    }
    sent += static_cast<size_t>(n);
  }
  shutdown(s.fd_, SHUT_WR);
  return true;
}

ProgramResult UrBackend::RunProgram() {
  ProgramResult r;
  if (program_.empty() || program_.back() != '\n') program_ += '\n';
  Socket s;
  std::string error;
  if (!Connect(&s, &error) || !AwaitState(s, &error) || !Send(s, &error)) {
    r.message = error;
    return r;
  }
  r.ok = true;
  r.bytes_sent = program_.size();
  r.message = "sent " + std::to_string(program_.size()) + " bytes of " + name_ + " to ur://" +
              Where() + "; the controller runs it (tcc-run does not monitor a robot run)";
  return r;
}

}  // namespace

std::string ParseUrUrl(std::string_view url, UrTarget* out) {
  constexpr std::string_view kScheme = "ur://";
  if (url.substr(0, kScheme.size()) != kScheme)
    return "expected ur://HOST[:PORT], not " + Quote(url);
  std::string_view rest = url.substr(kScheme.size());
  if (!rest.empty() && rest.back() == '/') rest.remove_suffix(1);
  std::string_view host = rest, port;
  if (!rest.empty() && rest.front() == '[') {
    size_t close = rest.find(']');
    if (close == std::string_view::npos) return "unclosed '[' in " + Quote(url);
    host = rest.substr(1, close - 1);
    std::string_view after = rest.substr(close + 1);
    if (!after.empty()) {
      if (after.front() != ':') return "expected ':PORT' after ']' in " + Quote(url);
      port = after.substr(1);
    }
  } else if (size_t colon = rest.rfind(':'); colon != std::string_view::npos) {
    host = rest.substr(0, colon);
    port = rest.substr(colon + 1);
  }
  if (host.empty()) return "no host in " + Quote(url);
  out->host = std::string(host);
  if (!port.empty()) {
    int p = 0;
    for (char c : port) {
      if (c < '0' || c > '9' || p > 65535) return "bad port " + Quote(port);
      p = p * 10 + (c - '0');
    }
    if (p < 1 || p > 65535) return "bad port " + Quote(port);
    out->port = p;
  }
  return "";
}

std::unique_ptr<Backend> MakeUrBackend(const UrTarget& target, std::string program,
                                       std::string program_name, const UrOptions& options) {
  return std::make_unique<UrBackend>(target, std::move(program), std::move(program_name), options);
}

}  // namespace tcc::runtime
