#pragma once
// Reading files that come from anywhere: never more than a limit, whatever the path names (a
// regular file, a device such as /dev/zero, a FIFO, a file that grows while it is read).

#include <cstdint>
#include <string>
#include <string_view>

namespace inet {

/// The whole content of `path`, at most `limit` bytes. Throws Error naming the file and what it
/// was read as (`what`: "net", "camera file", ...) when it does not exist, is a folder, cannot be
/// read, or holds more than `limit` bytes ("... is larger than the limit of 67108864 bytes").
std::string readFileLimited(const std::string& path, std::uint64_t limit, std::string_view what);

/// For readers that open the file themselves (PCL): throws Error naming the file unless it is a
/// regular file of at most `limit` bytes. A device or a FIFO, whose size cannot be known before it
/// is read, is refused.
void requireRegularFile(const std::string& path, std::uint64_t limit, std::string_view what);

}  // namespace inet
