#include "GStreamerSource.h"

#include <gst/gst.h>

#include <cmath>
#include <mutex>
#include <opencv2/videoio.hpp>

namespace inet::capture {

namespace {

void initGStreamer() {
  static std::once_flag once;
  std::call_once(once, [] { gst_init(nullptr, nullptr); });
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

}  // namespace

BlockInfo GStreamerSource::describe() {
  return BlockInfo("IO/GStreamerSource",
                   "Frames from any GStreamer pipeline (a camera, a network stream, a file, a test source), one per "
                   "pass, stamped with the time each arrived (system clock). The pipeline is checked by "
                   "GStreamer's parser before it starts, and a source that sends nothing within 'timeout' fails "
                   "the block instead of hanging the net. A pipeline that ends (num-buffers, the end of a file) "
                   "ends the stream.")
      .out(kImage, type::Image, "The current frame, 8-bit BGR or gray as the pipeline delivers it")
      .out(kIndex, type::Int, "The frame number, from 0")
      .param(ParamSpec::text("pipeline", "videotestsrc ! video/x-raw,width=640,height=480,framerate=30/1")
                 .withDoc("A gst-launch pipeline description. When it names no appsink, "
                          "'! videoconvert ! appsink' is added"))
      .param(ParamSpec::choice("frames", {"latest", "every"})
                 .withDoc("Which frames an added appsink keeps when the net is slower than the source")
                 .withChoiceDocs({"Only the newest: a live camera's latency stays one frame",
                                  "Every frame, queued: for files and recordings, where none may be lost"}))
      .param(ParamSpec::real("timeout", 5, 0.01, 3600, 0.5)
                 .withDoc("Seconds to wait for the pipeline to start and for each frame"))
      .flag(Source | Stream | Hardware);
}

std::string GStreamerSource::completePipeline(const std::string& pipeline, bool latest) {
  if (pipeline.find("appsink") != std::string::npos) return pipeline;
  return pipeline + " ! videoconvert ! appsink" + (latest ? " drop=true max-buffers=1" : "");
}

std::string GStreamerSource::parseProblem(const std::string& pipeline) {
  initGStreamer();
  GError* error = nullptr;
  GstElement* parsed = gst_parse_launch_full(pipeline.c_str(), nullptr, GST_PARSE_FLAG_FATAL_ERRORS, &error);
  std::string problem;
  if (error) {
    problem = error->message ? error->message : "the pipeline cannot be parsed";
    g_error_free(error);
  } else if (!parsed) {
    problem = "the pipeline cannot be parsed";
  }
  if (parsed) gst_object_unref(parsed);
  return problem;
}

void GStreamerSource::validate(std::vector<std::string>& problems) const {
  if (param<std::string>("pipeline").empty()) problems.push_back("parameter 'pipeline' is empty");
}

void GStreamerSource::paramChanged(std::string_view) { reset(); }

void GStreamerSource::reset() {
  capture_.reset();  // joins the capture thread, or leaves a stuck one behind
  stalled_.clear();
  index_ = 0;
}

void GStreamerSource::process(ProcessContext& ctx) {
  if (!stalled_.empty()) throw Error(stalled_);
  const double timeout = param<double>("timeout");
  if (!capture_) {
    const std::string text = param<std::string>("pipeline");
    if (text.empty()) throw Error("parameter 'pipeline' is empty: give a pipeline such as 'videotestsrc'");
    const std::string pipeline = completePipeline(text, param<std::string>("frames") == "latest");
    const std::string problem = parseProblem(pipeline);
    if (!problem.empty()) throw Error("pipeline '" + text + "': " + problem);
    auto cap = std::make_shared<cv::VideoCapture>();
    capture_ = std::make_unique<CaptureThread>(
        [cap, pipeline, text]() -> std::string {
          if (!cap->open(pipeline, cv::CAP_GSTREAMER))
            return "GStreamer cannot play the pipeline '" + text + "' (a source that is missing or busy, or caps "
                   "no element can produce)";
          return {};
        },
        [cap](cv::Mat& frame, std::int64_t&) { return cap->read(frame); }, [cap] { cap->release(); });
  }
  cv::Mat frame;
  std::int64_t ns = 0;
  std::string error;
  const auto wait = std::chrono::milliseconds(static_cast<std::int64_t>(std::ceil(timeout * 1000)));
  switch (capture_->next(frame, ns, wait, error)) {
    case CaptureThread::Result::Frame:
      ctx.setStamp(Stamp{ns, static_cast<std::uint64_t>(index_)});
      ctx.out(kImage, std::move(frame));
      ctx.out<std::int64_t>(kIndex, index_++);
      return;
    case CaptureThread::Result::End: {
      const bool none = index_ == 0;
      capture_.reset();
      index_ = 0;
      if (none) throw Error("the pipeline ended without sending a frame");
      // The previous pass had the last frame: this one ends the stream with nothing to add.
      ctx.endOfStream();
      ctx.skipPass();
      return;
    }
    case CaptureThread::Result::Failed:
      capture_.reset();
      throw Error(error);
    case CaptureThread::Result::TimedOut:
      stalled_ = (index_ == 0 ? "the pipeline sent no frame within " : "the pipeline stopped sending frames: none within ") +
                 seconds(timeout) + " (change a parameter or reset the net to try again)";
      throw Error(stalled_);
  }
}

}  // namespace inet::capture
