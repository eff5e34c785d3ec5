#include <QObject>

#include "RobotBlocks.h"
#include "logicnet/PluginManager.h"
#include "logicnet/RobotModel.h"
#include "logicnet/Types.h"

namespace inet::robot {

class RobotPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_robot.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    TypeRegistry::instance().add({inet::type::Robot, "Robot", "#b05ad0",
                                  "A robot model: links with their shapes, joints with axes and limits, the joint "
                                  "values and the world pose of every link (inet::RobotModel)",
                                  {},
                                  [](const Value& v) {
                                    const RobotModel& m = v.get<RobotModel>();
                                    return "robot '" + m.name + "': " + std::to_string(m.links.size()) + " links, " +
                                           std::to_string(m.movable.size()) + " movable joints";
                                  },
                                  {},
                                  {{viewkind::Robot, {}}}});
    r.add<LoadRobot>();
    r.add<ForwardKinematics>();
    r.add<ComposePose>();
    r.add<PoseFromValues>();
    r.add<PoseToValues>();
    r.add<SimulatedArm>();
  }
};

}  // namespace inet::robot

#include "RobotPlugin.moc"
