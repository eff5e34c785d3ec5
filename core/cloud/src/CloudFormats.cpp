// The files the point-cloud types are written to (.pcd, .ply), added to the types when
// LogicNetCloudFiles is loaded.
#include <filesystem>
#include <string>

#include "logicnet/CloudFiles.h"
#include "logicnet/Types.h"

namespace inet {

namespace {

// writeCloudFile's messages start with the path; the caller names the path itself.
std::string writeOne(const PointCloud& pc, const std::string& path) {
  if (pc.empty()) return "the point cloud is empty";
  try {
    writeCloudFile(pc, path, CloudData::Binary);
  } catch (const std::exception& e) {
    std::string m = e.what();
    return m.rfind(path + ": ", 0) == 0 ? m.substr(path.size() + 2) : m;
  }
  return {};
}

void addCloudFormats() {
  const std::vector<std::string> exts = {".pcd", ".ply"};
  auto& reg = TypeRegistry::instance();
  reg.extend(type::PointCloud, {{exts, "PCD or PLY, binary", [](const Value& v, const std::string& path, std::string&) {
                                   return writeOne(v.get<PointCloud>(), path);
                                 }}});
  reg.extend(type::Clouds, {{exts, "one PCD or PLY file per cloud: NAME_0.pcd, NAME_1.pcd, ...",
                             [](const Value& v, const std::string& path, std::string&) -> std::string {
                               const Clouds& cs = v.get<Clouds>();
                               if (cs.empty()) return "the list of clouds is empty";
                               const std::filesystem::path p(path);
                               for (std::size_t i = 0; i < cs.size(); ++i) {
                                 const std::string one =
                                     (p.parent_path() / (p.stem().string() + "_" + std::to_string(i) + p.extension().string()))
                                         .string();
                                 std::string e = writeOne(cs[i], one);
                                 if (!e.empty()) return one + ": " + e;
                               }
                               return {};
                             }}});
}

}  // namespace

bool registerCloudFormats() {
  static const bool done = (registerCloudTypes(), addCloudFormats(), true);
  return done;
}

}  // namespace inet
