#pragma once
// The address of an engine the test started with inet-run NET --serve ADDRESS (port 0 takes a
// free one, which inet-run prints: "serving NET at 127.0.0.1:PORT").

#include <string>

#include "ChildProcess.h"

namespace inet::test {

/// Reads the child's output up to the "serving ... at ADDRESS" line; the address, or "" when
/// the engine did not start.
inline std::string servedAddress(ChildProcess& p) {
  std::string line;
  if (!p.started() || !p.readUntil("serving ", line)) return {};
  const auto at = line.find(" at ");
  if (at == std::string::npos) return {};
  std::string addr = line.substr(at + 4);
  if (auto sp = addr.find(' '); sp != std::string::npos) addr.resize(sp);
  return addr;
}

}  // namespace inet::test
