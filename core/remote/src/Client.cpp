#include "logicnet/RemoteClient.h"

#include <grpcpp/grpcpp.h>

#include <fstream>
#include <future>
#include <sstream>
#include <thread>

#include "Codec.h"
#include "SharedArena.h"
#include "engine.grpc.pb.h"

namespace inet::remote {

namespace {

RemoteError toError(const grpc::Status& s, const std::string& address) {
  using K = RemoteError::Kind;
  switch (s.error_code()) {
    case grpc::StatusCode::UNAUTHENTICATED:
      return {K::Unauthenticated, "the engine at " + address + " refused the token: " + s.error_message()};
    case grpc::StatusCode::UNAVAILABLE:
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      return {K::Unavailable, "cannot reach the engine at " + address + ": " + s.error_message()};
    case grpc::StatusCode::INVALID_ARGUMENT:
    case grpc::StatusCode::FAILED_PRECONDITION:
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
      return {K::Refused, s.error_message()};
    default:
      return {K::Other, "the engine at " + address + ": " + s.error_message()};
  }
}

pb::ImageEncoding toProto(ImageEncoding e) {
  switch (e) {
    case ImageEncoding::Jpeg: return pb::JPEG;
    case ImageEncoding::Raw: return pb::RAW;
    case ImageEncoding::Png: break;
  }
  return pb::PNG;
}

}  // namespace

struct detail::ClientImpl {
  std::string address;
  ClientOptions options;
  std::unique_ptr<SharedArena> arena;  // the engine process's shared memory, when given
  std::shared_ptr<grpc::Channel> channel;
  std::unique_ptr<pb::Engine::Stub> rpc;  // gRPC's generated client of the Engine service

  void prepare(grpc::ClientContext& ctx, bool deadline) const {
    if (!options.token.empty()) ctx.AddMetadata("authorization", "Bearer " + options.token);
    if (deadline) ctx.set_deadline(std::chrono::system_clock::now() + options.timeout);
  }

  template <class Req, class Rep, class Call>
  Rep call(const Req& req, Call method) const {
    grpc::ClientContext ctx;
    prepare(ctx, true);
    Rep rep;
    grpc::Status s = ((*rpc).*method)(&ctx, req, &rep);
    if (!s.ok()) throw toError(s, address);
    return rep;
  }
};

Client::Client(std::string address, ClientOptions options) : impl_(std::make_shared<detail::ClientImpl>()) {
  impl_->address = std::move(address);
  impl_->options = std::move(options);
  if (impl_->options.sharedMemoryFd >= 0) impl_->arena = std::make_unique<SharedArena>(impl_->options.sharedMemoryFd, false);
  std::shared_ptr<grpc::ChannelCredentials> creds = grpc::InsecureChannelCredentials();
  if (!impl_->options.tlsRootCertFile.empty()) {
    std::ifstream f(impl_->options.tlsRootCertFile, std::ios::binary);
    if (!f) throw Error("cannot read the TLS certificate file '" + impl_->options.tlsRootCertFile + "'");
    std::ostringstream pem;
    pem << f.rdbuf();
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = pem.str();
    creds = grpc::SslCredentials(ssl);
  }
  grpc::ChannelArguments args;
  const int limit = static_cast<int>(std::min<std::size_t>(impl_->options.maxMessageBytes, INT32_MAX));
  args.SetMaxReceiveMessageSize(limit);
  args.SetMaxSendMessageSize(limit);
  // A lost engine is noticed within seconds, and a reconnect is tried soon after.
  args.SetInt(GRPC_ARG_KEEPALIVE_TIME_MS, 2000);
  args.SetInt(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 2000);
  args.SetInt(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, 1000);
  impl_->channel = grpc::CreateCustomChannel(impl_->address, creds, args);
  impl_->rpc = pb::Engine::NewStub(impl_->channel);
}

Client::~Client() = default;

const std::string& Client::address() const { return impl_->address; }

bool Client::waitForEngine(std::chrono::milliseconds timeout) {
  return impl_->channel->WaitForConnected(std::chrono::system_clock::now() + timeout);
}

RemoteNet Client::net() {
  const pb::NetState s = impl_->call<pb::GetNetRequest, pb::NetState>(pb::GetNetRequest(), &pb::Engine::Stub::GetNet);
  RemoteNet n;
  n.text = s.text();
  n.fileName = s.file_name();
  n.host = s.host();
  n.version = s.version();
  n.running = s.running();
  n.passes = s.passes();
  for (const auto& b : s.blocks()) n.blocks.push_back(fromProto(b));
  return n;
}

void Client::set(const std::vector<std::pair<std::string, std::string>>& assignments) {
  pb::SetParametersRequest req;
  req.set_quiet(impl_->options.quiet);
  for (const auto& [name, value] : assignments) {
    auto* a = req.add_assignments();
    a->set_name(name);
    a->set_value(value);
  }
  impl_->call<pb::SetParametersRequest, pb::SetParametersReply>(req, &pb::Engine::Stub::SetParameters);
}

std::vector<std::string> Client::replaceNet(const std::string& text, const std::string& sourceName,
                                            const std::string& fileName, bool quiet, const std::vector<int>& dirty) {
  pb::ReplaceNetRequest req;
  req.set_quiet(quiet || impl_->options.quiet);
  for (int id : dirty) req.add_dirty(id);
  req.set_text(text);
  req.set_source_name(sourceName);
  req.set_file_name(fileName);
  const auto rep = impl_->call<pb::ReplaceNetRequest, pb::ReplaceNetReply>(req, &pb::Engine::Stub::ReplaceNet);
  return {rep.problems().begin(), rep.problems().end()};
}

void Client::run(const RunSpec& spec) {
  pb::RunRequest req;
  switch (spec.mode) {
    case RunMode::Once: req.set_mode(pb::RunRequest::ONCE); break;
    case RunMode::Count: req.set_mode(pb::RunRequest::COUNT); break;
    case RunMode::UntilEndOfStream: req.set_mode(pb::RunRequest::UNTIL_END_OF_STREAM); break;
    case RunMode::Continuously: req.set_mode(pb::RunRequest::CONTINUOUSLY); break;
  }
  req.set_count(spec.count);
  req.set_min_period_ms(static_cast<std::uint32_t>(std::max<std::int64_t>(0, spec.minPeriod.count())));
  req.set_quiet(impl_->options.quiet);
  for (const auto& [name, value] : spec.set) {
    auto* a = req.add_assignments();
    a->set_name(name);
    a->set_value(value);
  }
  impl_->call<pb::RunRequest, pb::RunReply>(req, &pb::Engine::Stub::Run);
}

std::vector<RemoteValue> Client::values(const std::vector<std::string>& ports, ImageEncoding encoding) {
  pb::GetValuesRequest req;
  for (const auto& p : ports) req.add_ports(p);
  req.set_encoding(toProto(encoding));
  req.set_shared_memory(impl_->arena != nullptr);
  const auto rep = impl_->call<pb::GetValuesRequest, pb::GetValuesReply>(req, &pb::Engine::Stub::GetValues);
  std::vector<RemoteValue> out;
  out.reserve(rep.values_size());
  for (const auto& v : rep.values()) out.push_back(decodeValue(v, impl_->arena.get()));
  return out;
}

void Client::setInput(const std::string& input, const Value& value) {
  pb::SetInputRequest req;
  req.set_input(input);
  EncodeOptions o;
  o.encoding = pb::RAW;  // the pixels as they are: the net computes with exactly them
  encodeValue(value, o, *req.mutable_value());
  impl_->call<pb::SetInputRequest, pb::SetInputReply>(req, &pb::Engine::Stub::SetInput);
}

std::uint64_t Client::stop() {
  return impl_->call<pb::StopRequest, pb::StopReply>(pb::StopRequest(), &pb::Engine::Stub::Stop).passes();
}

namespace {

class StreamWatch final : public Watch {
 public:
  StreamWatch(std::shared_ptr<detail::ClientImpl> client, pb::WatchRequest req, WatchHandler handler)
      : client_(std::move(client)), handler_(std::move(handler)) {
    client_->prepare(ctx_, false);
    std::future<void> started = started_.get_future();
    thread_ = std::thread([this, req = std::move(req)] { loop(req); });
    // Returns once the engine has registered the stream (or refused it), so that nothing it
    // does from now on is missed.
    started.wait_for(client_->options.timeout);
  }
  ~StreamWatch() override {
    ours_ = true;
    ctx_.TryCancel();
    thread_.join();
  }
  bool active() const override { return active_.load(); }

 private:
  void loop(const pb::WatchRequest& req) {
    auto reader = client_->rpc->Watch(&ctx_, req);
    pb::Update u;
    while (reader->Read(&u)) {
      try {
        dispatch(u);
      } catch (const std::exception&) {
        // A handler's failure is its own; the stream goes on.
      }
    }
    const grpc::Status s = reader->Finish();
    active_ = false;
    markStarted();
    if (handler_.ended) handler_.ended(ours_ ? std::string() : s.ok() ? std::string("the engine ended the stream")
                                                                     : toError(s, client_->address).what());
  }

  void dispatch(const pb::Update& u, bool inBatch = false) {
    switch (u.what_case()) {
      case pb::Update::kBatch:
        if (inBatch) break;  // (never nested: a hostile engine's)
        for (const pb::Update& one : u.batch().updates()) {
          try {
            dispatch(one, true);
          } catch (const std::exception&) {
            // A handler's failure is its own; the rest of the batch goes on.
          }
        }
        break;
      case pb::Update::kEvent:
        if (handler_.event) handler_.event(fromProto(u.event()));
        break;
      case pb::Update::kPassReport:
        if (handler_.pass) handler_.pass(fromProto(u.pass_report()));
        break;
      case pb::Update::kValue:
        if (handler_.value) handler_.value(decodeValue(u.value(), client_->arena.get()));
        break;
      case pb::Update::kProgress:
        if (handler_.progress) {
          RemoteProgress p;
          p.pass = u.progress().pass_number();
          for (const auto& b : u.progress().blocks())
            p.blocks.push_back({b.id(), fromProto(b.status()), std::chrono::nanoseconds(b.duration_ns())});
          handler_.progress(p);
        }
        break;
      case pb::Update::kNetChanged:
        if (handler_.netChanged) handler_.netChanged(u.net_changed().what(), u.net_changed().text());
        break;
      case pb::Update::kDropped:
        if (handler_.eventsDropped) handler_.eventsDropped(u.dropped().events());
        break;
      case pb::Update::kStarted:
        markStarted();
        break;
      case pb::Update::WHAT_NOT_SET:
        break;
    }
  }

  void markStarted() {
    if (!startedSet_.exchange(true)) started_.set_value();
  }

  std::shared_ptr<detail::ClientImpl> client_;
  WatchHandler handler_;
  std::promise<void> started_;
  std::atomic<bool> startedSet_{false};
  grpc::ClientContext ctx_;
  std::atomic<bool> active_{true}, ours_{false};
  std::thread thread_;
};

}  // namespace

std::unique_ptr<Watch> Client::watch(const WatchOptions& o, WatchHandler handler) {
  pb::WatchRequest req;
  req.set_events(o.events);
  req.set_passes(o.passes);
  for (const auto& p : o.ports) req.add_ports(p);
  req.set_encoding(toProto(o.encoding));
  req.set_jpeg_quality(o.jpegQuality);
  req.set_max_rate(o.maxRate);
  req.set_all_views(o.allViews);
  req.set_net_changes(o.netChanges);
  req.set_mirror(o.mirror);
  req.set_progress(o.progress);
  req.set_shared_memory(impl_->arena != nullptr);
  req.set_batched(true);
  return std::make_unique<StreamWatch>(impl_, std::move(req), std::move(handler));
}

}  // namespace inet::remote
