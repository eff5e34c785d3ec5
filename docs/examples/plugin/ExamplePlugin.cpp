// An out-of-tree plug-in with one block: Example/Invert.
#include <QObject>
#include <logicnet/PluginManager.h>
#include <opencv2/core.hpp>

namespace example {

class Invert : public inet::Block {
  // Each port once: its place and its name. describe() checks the place; process() uses them.
  static constexpr inet::In kImageIn{0, "image"};
  static constexpr inet::Out kImageOut{0, "image"};

 public:
  static inet::BlockInfo describe() {
    return inet::BlockInfo("Example/Invert", "Inverts an 8-bit image: max - pixel.")
        .in(kImageIn, inet::type::Image, "8-bit image")
        .out(kImageOut, inet::type::Image, "Inverted image")
        .param(inet::ParamSpec::integer("max", 255, 0, 255).withDoc("The value pixels are subtracted from"));
  }
  void process(inet::ProcessContext& ctx) override {
    const cv::Mat& in = ctx.in<cv::Mat>(kImageIn);
    if (in.depth() != CV_8U) throw inet::Error("needs an 8-bit image, got " + cv::typeToString(in.type()));
    cv::Mat out;
    cv::subtract(cv::Scalar::all(param<int>("max")), in, out);
    ctx.out(kImageOut, std::move(out));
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
