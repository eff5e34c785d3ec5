#pragma once
// Keeps PCL's readers and writers from printing to the console: the cloud file functions
// report every problem themselves, as an Error that names the file.

namespace inet::cloud {

/// While at least one instance lives (in any thread), PCL's console verbosity is L_ALWAYS;
/// the last one to go restores the level it found. Thread-safe. Other threads' PCL messages
/// are silenced for that time too.
///
///     QuietPclConsole quiet;
///     pcl::PCDReader().read(path, blob);  // prints nothing
class QuietPclConsole {
 public:
  QuietPclConsole();
  ~QuietPclConsole();
  QuietPclConsole(const QuietPclConsole&) = delete;
  QuietPclConsole& operator=(const QuietPclConsole&) = delete;
};

}  // namespace inet::cloud
