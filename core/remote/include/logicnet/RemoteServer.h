#pragma once
// The engine service: a session's net served over gRPC (core/remote/proto/engine.proto), so
// that another program (the ImageNet Designer, a script) watches and tunes it while it runs.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace inet {
class Session;
}

namespace inet::remote {

struct ServerOptions {
  /// "host:port" (port 0: a free one, see Server::address()), "[::1]:port", or
  /// "unix:/path/engine.sock" for clients on the same machine.
  std::string address = "127.0.0.1:50051";
  /// Every request must carry it ("authorization: Bearer TOKEN"). Required for an address that
  /// is not loopback or a Unix socket.
  std::string token = {};
  /// PEM files: serve TLS instead of plain TCP (both or neither).
  std::string tlsCertFile = {}, tlsKeyFile = {};
  /// The largest request and reply, in bytes.
  std::size_t maxMessageBytes = 64u << 20;
  /// Watch streams served at once; more are refused (RESOURCE_EXHAUSTED).
  int maxWatchers = 16;
  /// A shared memory file the owner of this process maps too (inet-run --shared-memory-fd): raw
  /// images to the streams that ask for it go there. -1: none.
  int sharedMemoryFd = -1;
};

/// True for loopback addresses ("127.0.0.1:1", "localhost:1", "[::1]:1") and Unix sockets.
bool isLocalAddress(std::string_view address);

/// Serves a session until destroyed. The session is shared (Session::share()) and must
/// outlive the server; the application may go on running it itself, while clients edit its
/// parameters, replace its net, run and stop it, and watch its results.
///
///   inet::Session session("nets/robot-look.inet");
///   inet::remote::Server server(session, {.address = "0.0.0.0:50051", .token = secret});
///   for (;;) session.run();        // clients see each pass; their edits apply from the next
class Server {
 public:
  /// Starts listening. Throws inet::Error naming the address when it cannot listen there, when
  /// a non-local address has no token, or when a TLS file cannot be read.
  explicit Server(Session& session, ServerOptions options = {});
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// The address clients connect to, with the port chosen for port 0.
  const std::string& address() const;
  /// Ends every stream and stops listening (the destructor does it too). The session goes on.
  void shutdown();
  /// Requests refused for a missing or wrong token so far.
  std::uint64_t refusedRequests() const;
  /// Watch streams open now.
  std::size_t watchStreams() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inet::remote

/// For programs that load the library only when they serve (dlopen "libLogicNetRemote.so.0",
/// as inet-run --serve does, so that its start-up does not pay for gRPC): starts a Server on
/// `session` and returns it, with its address in `message`; on failure returns null with the
/// reason in `message`. inet_remote_server_destroy() ends it.
extern "C" void* inet_remote_server_create(inet::Session* session, const inet::remote::ServerOptions* options,
                                           std::string* message);
extern "C" void inet_remote_server_destroy(void* server);
