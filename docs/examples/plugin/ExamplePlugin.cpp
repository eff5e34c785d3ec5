// An out-of-tree plug-in with one block: Example/Invert.
#include <QObject>
#include <logicnet/PluginManager.h>
#include <opencv2/core.hpp>

namespace example {

class Invert : public inet::Block {
 public:
  static inet::BlockInfo describe() {
    return inet::BlockInfo("Example/Invert", "Inverts an 8-bit image: max - pixel.")
        .in("image", inet::type::Image, "8-bit image")
        .out("image", inet::type::Image, "Inverted image")
        .param(inet::ParamSpec::integer("max", 255, 0, 255).withDoc("The value pixels are subtracted from"));
  }
  void process(inet::ProcessContext& ctx) override {
    const cv::Mat& in = ctx.in<cv::Mat>("image");
    if (in.depth() != CV_8U) throw inet::Error("needs an 8-bit image, got " + cv::typeToString(in.type()));
    cv::Mat out;
    cv::subtract(cv::Scalar::all(param<int>("max")), in, out);
    ctx.out("image", std::move(out));
  }
};

class ExamplePlugin : public QObject, public inet::Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "example.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(inet::BlockRegistry& r) override { r.add<Invert>(); }
};

}  // namespace example

#include "ExamplePlugin.moc"
