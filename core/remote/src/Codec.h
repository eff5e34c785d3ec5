#pragma once
// Internal: values, block states and events to and from the service's messages.

#include <string>
#include <vector>

#include <functional>
#include <optional>

#include "engine.pb.h"
#include "logicnet/Events.h"
#include "logicnet/Executor.h"
#include "logicnet/RemoteClient.h"
#include "logicnet/Pose.h"
#include "logicnet/Value.h"

namespace inet::remote {

namespace pb = imagenets::remote::v1;

class SharedArena;

struct EncodeOptions {
  pb::ImageEncoding encoding = pb::PNG;
  int jpegQuality = 90;
  bool allViews = false;
  /// Raw images of at least sharedMinBytes go there (null: through the message).
  SharedArena* arena = nullptr;
  std::size_t sharedMinBytes = 64u << 10;
};

/// `v`'s views (the first 2D and the first 3D one, or all of them) into `out`.
/// Puts `bytes` bytes, written by `fill`, in options.arena when there is one and they are at
/// least options.sharedMinBytes and fit: their place, else nothing (they go in the message).
std::optional<pb::SharedRef> writeShared(const EncodeOptions& options, std::size_t bytes,
                                         const std::function<void(unsigned char*)>& fill);
void encodeValue(const Value& v, const EncodeOptions& options, pb::PortValue& out);
/// One view's payload (`payload` is viewAs(v, kind)); false when the kind has no message.
bool encodeView(const std::string& kind, const Value& payload, const EncodeOptions& options, pb::View& out);
/// A view back into its kind's payload; an empty value, with `error` set, when the message is
/// malformed (sizes that do not add up, an image that does not decode).
/// `arena`: the shared memory images may be in (null: none mapped).
Value decodeView(const pb::View& view, std::string& error, const SharedArena* arena = nullptr);
RemoteValue decodeValue(const pb::PortValue& in, const SharedArena* arena = nullptr);

/// Poses as 4 x 4 matrices, row by row; getPose() is false (with `error`) for another count.
void putPose(const Pose& p, pb::Pose& out);
bool getPose(const pb::Pose& in, Pose& out, std::string& error);

/// Robot models (RobotCodec.cpp).
bool encodeRobotView(const Value& payload, pb::View& out);
Value decodeRobotView(const pb::View& view, std::string& error);

/// Point clouds (CloudCodec.cpp, the only file that includes PCL).
/// Large clouds go through `o.arena` when there is one.
bool encodeCloudView(const std::string& kind, const Value& payload, const EncodeOptions& o, pb::View& out);
Value decodeCloudView(const pb::View& view, std::string& error, const SharedArena* arena);

pb::BlockStatus toProto(BlockStatus s);
BlockStatus fromProto(pb::BlockStatus s);
void toProto(const Event& e, pb::Event& out);
Event fromProto(const pb::Event& e);
RemoteBlock fromProto(const pb::BlockState& b);
RemotePass fromProto(const pb::PassReport& p);

}  // namespace inet::remote
