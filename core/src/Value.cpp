#include "logicnet/Value.h"

namespace inet {

bool Value::toDouble(double& out) const {
  if (is<double>()) { out = get<double>(); return true; }
  if (is<std::int64_t>()) { out = static_cast<double>(get<std::int64_t>()); return true; }
  if (is<bool>()) { out = get<bool>() ? 1.0 : 0.0; return true; }
  return false;
}

// describe() is defined with the type registry (Types.cpp): a value describes itself through its type.

}  // namespace inet
