#include "logicnet/ReadFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "logicnet/Error.h"

namespace inet {

namespace fs = std::filesystem;

namespace {
std::string limitText(std::string_view what, const std::string& path, std::uint64_t limit) {
  return std::string(what) + " '" + path + "' is larger than the limit of " + std::to_string(limit) + " bytes";
}

// What `path` is; throws when it is missing or a folder. A regular file larger than `limit` is
// refused before anything is read.
fs::file_status existingFile(const std::string& path, std::uint64_t limit, std::string_view what) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw Error(std::string(what) + " '" + path + "' does not exist");
  if (fs::is_directory(st)) throw Error(std::string(what) + " '" + path + "' is a folder, not a file");
  if (fs::is_regular_file(st)) {
    const auto size = fs::file_size(path, ec);
    if (!ec && size > limit) throw Error(limitText(what, path, limit));
  }
  return st;
}
}  // namespace

std::string readFileLimited(const std::string& path, std::uint64_t limit, std::string_view what) {
  existingFile(path, limit, what);
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw Error(std::string(what) + " '" + path + "' cannot be read: " + std::strerror(errno));
  // Read in pieces up to one byte past the limit: a device, a FIFO or a growing file tells its
  // size only by its end.
  std::string out;
  char buf[65536];
  for (;;) {
    const std::size_t n = std::fread(buf, 1, sizeof buf, f.get());
    if (n > 0) {
      if (out.size() + n > limit) throw Error(limitText(what, path, limit));
      out.append(buf, n);
    }
    if (n < sizeof buf) {
      if (std::ferror(f.get())) throw Error(std::string(what) + " '" + path + "' cannot be read: " + std::strerror(errno));
      break;
    }
  }
  return out;
}

void requireRegularFile(const std::string& path, std::uint64_t limit, std::string_view what) {
  if (!fs::is_regular_file(existingFile(path, limit, what)))
    throw Error(std::string(what) + " '" + path + "' is not a regular file (a device or a pipe has no size to check)");
}

}  // namespace inet
