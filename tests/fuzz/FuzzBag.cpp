// libFuzzer harness of the recordings reader (IO/Replay's): the bytes as a ROS 1 bag file,
// opened with rosbag's storage library, its topics listed and every message read and turned
// into OpenCV, Eigen and PCL values as a replay does. A broken or hostile file gives messages
// or rosbag's error (a std::runtime_error, which the block reports with the file's name);
// anything else is a finding.

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "RosBag.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // A file of its own for every input (the reader remembers the files it checked, by inode).
  struct Fd {
    int fd = ::memfd_create("fuzz-bag", 0);
    ~Fd() {
      if (fd >= 0) ::close(fd);
    }
  } f;
  const std::string path = "/proc/self/fd/" + std::to_string(f.fd);
  if (f.fd < 0 || ::pwrite(f.fd, data, size, 0) != static_cast<ssize_t>(size)) return 0;
  try {
    inet::ros1::Reader r(path);
    std::vector<std::string> topics;
    for (const auto& [topic, type] : r.topics()) topics.push_back(topic);
    if (!r.start(topics, 0)) return 0;
    for (int n = 0; n < 10000 && !r.atEnd(); ++n) {
      (void)r.nextTimeNs();
      (void)r.next();
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
