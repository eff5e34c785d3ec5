#include <QObject>

#include "DeviceBlocks.h"
#include "RobotBlocks.h"
#include "SimulatedCamera.h"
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
    r.add<PoseFromMatrix>();
    r.add<SimulatedArm>();
    TypeRegistry::instance().add({inet::type::RobotDevice, "Robot device", "#7a3fa0",
                                  "A handle on a robot device: an arm, a pan-tilt head or another group of joints "
                                  "that report where they are and move to targets (inet::RobotDeviceHandle)",
                                  {},
                                  [](const Value& v) {
                                    const RobotDeviceHandle& d = v.get<RobotDeviceHandle>();
                                    if (!d) return std::string("no device");
                                    DeviceState s = d->read();
                                    std::string text = d->name() + ": " + std::to_string(d->joints().size()) +
                                                       " joints, " + motionName(s.motion) + ", " +
                                                       std::to_string(d->moves()) + " moves";
                                    if (s.motion == DeviceState::Motion::Fault) text += " (" + s.fault + ")";
                                    return text;
                                  }});
    r.add<SimulatedDeviceBlock>();
    r.add<MoveToJoints>();
    r.add<MoveToPose>();
    r.add<PanTilt>();
    r.add<JointState>();
    r.add<SimulatedCamera>();
  }
};

}  // namespace inet::robot

#include "RobotPlugin.moc"
