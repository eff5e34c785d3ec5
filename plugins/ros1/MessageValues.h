#pragma once
// Values to and from messages (Message.h), the one mapping the bag and ros plug-ins share:
// images (raw or compressed), cameras, poses, clouds, posed robots (joint states), numbers and
// the std_msgs scalars and text.

#include "Message.h"
#include "logicnet/Value.h"

namespace inet::ros1 {

/// The message `v` travels as; false when its type has none. `compressed`: an image becomes a
/// sensor_msgs/CompressedImage (m.text says the format).
bool toMessage(const Value& v, Message& m, bool compressed = false);

/// The project's data type a message of `kind` becomes.
const char* dataTypeOf(Kind k);

/// A message as a value, stamped as its header says; a headerless kind is stamped with
/// m.timeNs (the bag time, or when it arrived). A joint state becomes numbers (the positions).
Value toValue(Message&& m);

}  // namespace inet::ros1
