#pragma once
// Plug-ins described by a process of their own (inet-plugin-scan), as GStreamer's registry does:
// a plug-in that crashes, ends the process or hangs while it loads is told with its path and
// why, and the program that looks for plug-ins goes on.

#include <chrono>
#include <string>
#include <vector>

#include "logicnet/PluginManager.h"

namespace inet::scan {

struct Outcome {
  enum class Kind {
    Described,  ///< the scanner loaded it: `record` says what it registered
    Refused,    ///< the scanner could not load it, and says why (`record.error`): not a plug-in, ...
    Crashed,    ///< it took the scanner down with a signal (`why`)
    Exited,     ///< it ended the scanner's process (`why`: the exit code)
    Hung,       ///< it did not finish loading in time
    NoScanner,  ///< no scanner to run (`why`): the caller loads it itself
  };
  Kind kind = Kind::NoScanner;
  PluginRecord record;  ///< Described, Refused
  std::string why;      ///< the others, in words: "crashed while loading: SIGSEGV (...)"
};

/// The scanner program: $INET_PLUGIN_SCANNER ("off": none), else inet-plugin-scan in
/// imagenets/ beside the LogicNet library (where the plug-ins folder is). Empty: none.
std::string scannerPath();
/// How long a plug-in may take to load: $INET_PLUGIN_SCAN_TIMEOUT seconds, else 20 s.
std::chrono::milliseconds timeout();

/// Describes each file in a child process of its own, up to `parallel` at a time; the outcomes
/// in the order of `paths`.
std::vector<Outcome> describe(const std::vector<std::string>& paths, const std::string& scanner,
                              std::chrono::milliseconds timeout, int parallel);

}  // namespace inet::scan
