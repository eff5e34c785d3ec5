// The point-cloud types: what their values say of themselves and how the 3D view shows them.
// Registered when the library is loaded; their file formats come with LogicNetCloudFiles.
#include <string>

#include "logicnet/Lists.h"
#include "logicnet/PointCloud.h"
#include "logicnet/Types.h"

namespace inet {

namespace {

std::string points(std::size_t n) { return std::to_string(n) + (n == 1 ? " point" : " points"); }

void addCloudTypes() {
  auto& reg = TypeRegistry::instance();
  reg.add({type::PointCloud, "Point cloud", "#d81b60", "coloured 3-D points (pcl::PointCloud<pcl::PointXYZRGB>)", {},
           [](const Value& v) {
             const PointCloud& c = v.get<PointCloud>();
             std::string s = "point cloud of " + points(c.size());
             if (c.height > 1) s += " (organized " + std::to_string(c.width) + "x" + std::to_string(c.height) + ")";
             return s;
           },
           {},
           {{viewkind::Cloud, {}}}});
  reg.add({type::Clouds, "Point clouds", "#ad1457",
           "a list of point clouds (std::vector<pcl::PointCloud<pcl::PointXYZRGB>>), e.g. clusters", {},
           [](const Value& v) {
             const Clouds& cs = v.get<Clouds>();
             std::size_t n = 0;
             for (const auto& c : cs) n += c.size();
             return std::to_string(cs.size()) + (cs.size() == 1 ? " cloud, " : " clouds, ") + points(n);
           },
           {},
           {{viewkind::Clouds, {}}}});
  registerListType(type::Clouds, type::PointCloud, [](const Value& v) {
    std::vector<Value> items;
    for (const PointCloud& c : v.get<Clouds>()) items.push_back(Value::make<PointCloud>(type::PointCloud, c));
    return items;
  });
}

}  // namespace

bool registerCloudTypes() {
  static const bool done = (addCloudTypes(), true);
  return done;
}

}  // namespace inet
