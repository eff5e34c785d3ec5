#include "logicnet/DataPath.h"

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace inet {

namespace {
constexpr const char* kOpenCvSamples = "/usr/share/doc/opencv-doc/examples/data";

bool present(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

}  // namespace

std::vector<std::string> dataSearchPath() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("INET_DATA_PATH")) {
    std::string all(env);
    for (std::size_t start = 0; start <= all.size();) {
      const std::size_t end = std::min(all.find(':', start), all.size());
      if (end > start) dirs.push_back(all.substr(start, end - start));
      start = end + 1;
    }
  }
  dirs.push_back(INET_DATADIR);
  dirs.push_back(kOpenCvSamples);
  return dirs;
}

std::vector<std::string> dataPlaces(const std::string& base) {
  std::error_code ec;
  std::vector<std::string> places{base.empty() ? fs::current_path(ec).string() : base};
  for (std::string& dir : dataSearchPath()) places.push_back(std::move(dir));
  return places;
}

std::string findDataFile(const std::string& base, const std::string& path) {
  if (path.empty()) return {};
  const fs::path p(path);
  if (p.is_absolute()) return present(p) ? path : std::string();
  for (const std::string& dir : dataPlaces(base))
    if (const fs::path there = (fs::path(dir) / p).lexically_normal(); present(there)) return there.string();
  return {};
}

std::string dataNotFound(const std::string& base, const std::string& path) {
  if (fs::path(path).is_absolute()) return "'" + path + "' does not exist";
  const std::vector<std::string> places = dataPlaces(base);
  std::string text = "'" + path + "' is not in ";
  for (std::size_t i = 0; i < places.size(); ++i)
    text += (i == 0 ? "" : i + 1 == places.size() ? " or " : ", ") + places[i];
  return text + " (the net's folder, then $INET_DATA_PATH, the installed data and OpenCV's sample data)";
}

}  // namespace inet
