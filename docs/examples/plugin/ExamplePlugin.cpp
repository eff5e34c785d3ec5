// An out-of-tree plug-in with two blocks, Example/Invert and Example/ChannelStats, and a data
// type of its own, "example.stats", that prints, saves and shows in the Designer without a
// line of the project changed: the type brings its description, its file format and its view.
#include <QObject>
#include <fstream>
#include <logicnet/PluginManager.h>
#include <logicnet/Types.h>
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

// ---- a data type of the plug-in's own ----

/// The payload of type "example.stats": per channel, the smallest, largest and mean value.
struct ChannelStats {
  std::vector<double> min, max, mean;
};
inline constexpr const char* kStatsType = "example.stats";

class ChannelStatsBlock : public inet::Block {
  static constexpr inet::In kImageIn{0, "image"};
  static constexpr inet::Out kStatsOut{0, "stats"};

 public:
  static inet::BlockInfo describe() {
    return inet::BlockInfo("Example/ChannelStats", "Smallest, largest and mean value of each channel of an image.")
        .in(kImageIn, inet::type::Image, "Image, any depth, 1 to 4 channels")
        .out(kStatsOut, kStatsType, "The statistics, one row per channel");
  }
  void process(inet::ProcessContext& ctx) override {
    const cv::Mat& in = ctx.in<cv::Mat>(kImageIn);
    if (in.empty() || in.channels() > 4) throw inet::Error("input 'image' must be a non-empty image of 1 to 4 channels");
    ChannelStats s;
    const cv::Scalar mean = cv::mean(in);
    for (int c = 0; c < in.channels(); ++c) {
      cv::Mat one;
      cv::extractChannel(in, one, c);
      double lo = 0, hi = 0;
      cv::minMaxLoc(one, &lo, &hi);
      s.min.push_back(lo);
      s.max.push_back(hi);
      s.mean.push_back(mean[c]);
    }
    ctx.out(kStatsOut, std::move(s));
  }
};

// What the type can do: say what a value is, be written as CSV, be shown as a table.
inet::TypeInfo statsType() {
  inet::TypeInfo t{kStatsType, "Channel statistics", "#00838f", "smallest, largest and mean value per channel", {}};
  t.describe = [](const inet::Value& v) {
    const ChannelStats& s = v.get<ChannelStats>();
    std::string text = std::to_string(s.mean.size()) + " channel(s), mean";
    for (double m : s.mean) text += " " + std::to_string(m);
    return text;
  };
  t.formats = {{{".csv"}, "CSV: channel,min,max,mean",
                [](const inet::Value& v, const std::string& path, std::string&) -> std::string {
                  const ChannelStats& s = v.get<ChannelStats>();
                  std::ofstream o(path);
                  if (!o) return "cannot open for writing";
                  o.precision(17);
                  o << "channel,min,max,mean\n";
                  for (std::size_t c = 0; c < s.mean.size(); ++c)
                    o << c << ',' << s.min[c] << ',' << s.max[c] << ',' << s.mean[c] << '\n';
                  return o ? "" : "cannot write";
                }}};
  t.views = {{inet::viewkind::Table, [](const inet::Value& v) {
                const ChannelStats& s = v.get<ChannelStats>();
                inet::Table table;
                table.columns = {"min", "max", "mean"};
                for (std::size_t c = 0; c < s.mean.size(); ++c) {
                  table.rowNames.push_back("channel " + std::to_string(c));
                  table.rows.push_back({s.min[c], s.max[c], s.mean[c]});
                }
                return inet::Value::make<inet::Table>(inet::type::Table, std::move(table));
              }}};
  return t;
}

class ExamplePlugin : public QObject, public inet::Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "example.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(inet::BlockRegistry& r) override {
    inet::TypeRegistry::instance().add(statsType());
    r.add<Invert>();
    r.add<ChannelStatsBlock>();
  }
};

}  // namespace example

#include "ExamplePlugin.moc"
