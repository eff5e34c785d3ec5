#include "GStreamerSource.h"

#include <gst/app/gstappsink.h>
#include <gst/gst.h>
#include <gst/video/video.h>

#include <cmath>
#include <mutex>
#include <opencv2/core.hpp>

namespace inet::capture {

namespace {

void initGStreamer() {
  static std::once_flag once;
  std::call_once(once, [] { gst_init(nullptr, nullptr); });
}


std::int64_t nowNs(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

}  // namespace

// A parsed pipeline and its appsink; the pipeline is stopped (state NULL) when this goes.
struct GStreamerSource::Pipeline {
  GstElement* pipeline = nullptr;
  GstAppSink* sink = nullptr;
  bool live = false;
  std::string text;  // as the user wrote it, for messages

  ~Pipeline() {
    if (pipeline) {
      gst_element_set_state(pipeline, GST_STATE_NULL);  // synchronous: streaming threads are joined
      gst_object_unref(pipeline);
    }
    if (sink) gst_object_unref(sink);
  }

  // The first error the pipeline posted, or "".
  std::string busError() const {
    GstBus* bus = gst_element_get_bus(pipeline);
    std::string why;
    if (GstMessage* m = gst_bus_pop_filtered(bus, GST_MESSAGE_ERROR)) {
      GError* error = nullptr;
      gchar* debug = nullptr;
      gst_message_parse_error(m, &error, &debug);
      why = std::string(GST_OBJECT_NAME(GST_MESSAGE_SRC(m))) + ": " + (error && error->message ? error->message : "error");
      if (error) g_error_free(error);
      g_free(debug);
      gst_message_unref(m);
    }
    gst_object_unref(bus);
    return why;
  }
};

BlockInfo GStreamerSource::describe() {
  return BlockInfo("IO/GStreamerSource",
                   "Frames from any GStreamer pipeline (a camera, a network stream, a file, a test source), one per "
                   "pass. A live source's frames are stamped with their capture time (system clock), others with "
                   "their time in the stream. The pipeline is checked by GStreamer's parser, and each frame is "
                   "pulled with a timeout: a source that sends nothing within 'timeout' fails the block instead of "
                   "hanging the net. A pipeline that ends (num-buffers, the end of a file) ends the stream.")
      .out(kImage, type::Image, "The current frame, 8-bit BGR or gray as the pipeline delivers it")
      .out(kIndex, type::Int, "The frame number, from 0")
      .out(kCamera, type::Camera, "The camera model of 'calibration'; no value when it is not set")
      .param(ParamSpec::text("pipeline", "videotestsrc ! video/x-raw,width=640,height=480,framerate=30/1")
                 .withDoc("A gst-launch pipeline description. When it names no appsink, "
                          "'! videoconvert ! appsink' is added"))
      .param(ParamSpec::choice("frames", {"latest", "every"})
                 .withDoc("Which frames an added appsink keeps when the net is slower than the source")
                 .withChoiceDocs({"Only the newest: a live camera's latency stays one frame",
                                  "Every frame, queued: for files and recordings, where none may be lost"}))
      .param(ParamSpec::real("timeout", 5, 0.01, 3600, 0.5)
                 .withDoc("Seconds to wait for the pipeline to start and for each frame"))
      .param(Calibration::param())
      .flag(Source | Stream | Hardware);
}

std::string GStreamerSource::completePipeline(const std::string& pipeline, bool latest) {
  if (pipeline.find("appsink") != std::string::npos) return pipeline;
  // sync=false: a frame is handed on when it arrives, not held until its presentation time (a
  // live source is paced by the device, a file is read as fast as the net takes its frames).
  // Every frame: a short queue that holds the source back while it is full (never a frame lost,
  // never the memory of a whole file).
  return pipeline + " ! videoconvert ! appsink name=inet_sink sync=false" +
         (latest ? " drop=true max-buffers=1" : " max-buffers=4");
}

void GStreamerSource::validate(std::vector<std::string>& problems) const {
  if (param<std::string>("pipeline").empty()) problems.push_back("parameter 'pipeline' is empty");
}

GStreamerSource::~GStreamerSource() { releaseWithin2s(std::move(pipeline_)); }

void GStreamerSource::paramChanged(std::string_view name) {
  if (name != "calibration") reset();  // a new model needs no new pipeline
}

void GStreamerSource::reset() {
  releaseWithin2s(std::move(pipeline_));
  index_ = 0;
}

namespace {

// The pipeline parsed and set playing; throws an Error with GStreamer's words.
std::shared_ptr<GStreamerSource::Pipeline> start(const std::string& text, bool latest) {
  initGStreamer();
  const std::string description = GStreamerSource::completePipeline(text, latest);
  auto p = std::make_shared<GStreamerSource::Pipeline>();
  p->text = text;
  GError* error = nullptr;
  p->pipeline = gst_parse_launch_full(description.c_str(), nullptr, GST_PARSE_FLAG_FATAL_ERRORS, &error);
  if (error || !p->pipeline) {
    std::string why = error && error->message ? error->message : "it cannot be parsed";
    if (error) g_error_free(error);
    throw Error("pipeline '" + text + "': " + why);
  }
  // The appsink: the one added, or the user's (the first appsink among the sinks).
  if (GST_IS_BIN(p->pipeline)) {
    GstIterator* it = gst_bin_iterate_sinks(GST_BIN(p->pipeline));
    GValue item = G_VALUE_INIT;
    while (!p->sink && gst_iterator_next(it, &item) == GST_ITERATOR_OK) {
      auto* e = GST_ELEMENT(g_value_get_object(&item));
      if (GST_IS_APP_SINK(e)) p->sink = GST_APP_SINK(gst_object_ref(e));
      g_value_reset(&item);
    }
    g_value_unset(&item);
    gst_iterator_free(it);
  } else if (GST_IS_APP_SINK(p->pipeline)) {
    p->sink = GST_APP_SINK(gst_object_ref(p->pipeline));
  }
  if (!p->sink) throw Error("pipeline '" + text + "': it has no appsink to take frames from");
  // Frames the block can hand on without a conversion of its own.
  GstCaps* caps = gst_caps_from_string("video/x-raw,format=(string){BGR,GRAY8}");
  gst_app_sink_set_caps(p->sink, caps);
  gst_caps_unref(caps);
  // Paused first: a live source says so there (it cannot preroll), which decides the stamps.
  GstStateChangeReturn r = gst_element_set_state(p->pipeline, GST_STATE_PAUSED);
  p->live = r == GST_STATE_CHANGE_NO_PREROLL;
  if (r != GST_STATE_CHANGE_FAILURE) r = gst_element_set_state(p->pipeline, GST_STATE_PLAYING);
  if (r == GST_STATE_CHANGE_FAILURE) {
    const std::string why = p->busError();
    throw Error("pipeline '" + text + "' cannot play" + (why.empty() ? std::string() : ": " + why));
  }
  return p;
}

}  // namespace

void GStreamerSource::process(ProcessContext& ctx) {
  const std::string text = param<std::string>("pipeline");
  if (text.empty()) throw Error("parameter 'pipeline' is empty: give a pipeline such as 'videotestsrc'");
  if (!pipeline_) pipeline_ = start(text, param<std::string>("frames") == "latest");
  Pipeline& p = *pipeline_;
  const double timeout = param<double>("timeout");
  GstSample* sample =
      gst_app_sink_try_pull_sample(p.sink, static_cast<GstClockTime>(std::llround(timeout * 1e9)));
  if (!sample) {
    const std::string why = p.busError();
    if (!why.empty()) {
      releaseWithin2s(std::move(pipeline_));
      throw Error("pipeline '" + text + "' failed: " + why);
    }
    if (gst_app_sink_is_eos(p.sink)) {
      const bool none = index_ == 0;
      releaseWithin2s(std::move(pipeline_));
      index_ = 0;
      if (none) throw Error("the pipeline ended without sending a frame");
      // The previous pass had the last frame: this one ends the stream with nothing to add.
      ctx.endOfStream();
      ctx.skipPass();
      return;
    }
    throw Error((index_ == 0 ? "the pipeline sent no frame within " : "the pipeline stopped sending frames: none within ") +
                formatParam(timeout) + " s");
  }
  GstCaps* caps = gst_sample_get_caps(sample);
  GstVideoInfo info;
  GstBuffer* buffer = gst_sample_get_buffer(sample);
  GstMapInfo map;
  if (!caps || !gst_video_info_from_caps(&info, caps) || !buffer || !gst_buffer_map(buffer, &map, GST_MAP_READ)) {
    gst_sample_unref(sample);
    throw Error("pipeline '" + text + "' sent a frame that is not raw video");
  }
  const int type = GST_VIDEO_INFO_FORMAT(&info) == GST_VIDEO_FORMAT_GRAY8 ? CV_8UC1 : CV_8UC3;
  cv::Mat frame = cv::Mat(GST_VIDEO_INFO_HEIGHT(&info), GST_VIDEO_INFO_WIDTH(&info), type, map.data,
                          static_cast<std::size_t>(GST_VIDEO_INFO_PLANE_STRIDE(&info, 0)))
                      .clone();
  // The capture time: a live source's buffer time on the pipeline clock (the system's monotonic
  // clock), moved to the Unix epoch; a file's or test source's time in the stream.
  std::int64_t ns = 0;
  const GstClockTime pts = GST_BUFFER_PTS(buffer);
  if (p.live && GST_CLOCK_TIME_IS_VALID(pts)) {
    const std::int64_t monotonic = static_cast<std::int64_t>(gst_element_get_base_time(p.pipeline) + pts);
    ns = monotonic + (wallClockNs() - nowNs(CLOCK_MONOTONIC));
  } else if (GST_CLOCK_TIME_IS_VALID(pts)) {
    ns = static_cast<std::int64_t>(pts);
  } else {
    ns = wallClockNs();
  }
  gst_buffer_unmap(buffer, &map);
  gst_sample_unref(sample);
  ctx.setStamp(Stamp{ns, static_cast<std::uint64_t>(index_)});
  calibration_.output(ctx, kCamera, baseDir(), param<std::string>("calibration"), frame.size());
  ctx.out(kImage, std::move(frame));
  ctx.out<std::int64_t>(kIndex, index_++);
}

}  // namespace inet::capture
