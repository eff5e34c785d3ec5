// libFuzzer harness of what a client of the engine service reads from the network: the bytes
// as one update of a Watch stream (a value with its views, a pass report, an event), decoded as
// the Designer decodes it, then made into the value it shows. A hostile or broken engine may
// send anything: the decoder gives values or leaves them out, nothing else.

#include <cstdint>

#include "Codec.h"
#include "logicnet/RemoteClient.h"
#include "logicnet/Types.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  imagenets::remote::v1::Update u;
  if (!u.ParseFromArray(data, static_cast<int>(size))) return 0;
  if (u.has_value()) {
    const inet::remote::RemoteValue v = inet::remote::decodeValue(u.value());
    const inet::Value shown = v.toValue();
    for (const std::string& kind : inet::viewKinds(shown)) (void)inet::viewAs(shown, kind);
    (void)shown.describe();
  } else if (u.has_pass_report()) {
    (void)inet::remote::fromProto(u.pass_report());
  } else if (u.has_event()) {
    (void)inet::remote::fromProto(u.event());
  }
  return 0;
}
