#include <chrono>
#include "GenICamCamera.h"

#include <arpa/inet.h>
#include <arv.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <opencv2/imgproc.hpp>

namespace inet::capture {

namespace {

// An aravis call's GError as an exception that names what was being done.
void check(GError*& error, const std::string& what) {
  if (!error) return;
  std::string message = what + ": " + (error->message ? error->message : "failed");
  g_clear_error(&error);
  throw Error(message);
}


// A frame of a GenICam pixel format as an OpenCV image (BGR for colour, demosaiced for Bayer).
cv::Mat toMat(ArvBuffer* buffer) {
  const int w = arv_buffer_get_image_width(buffer), h = arv_buffer_get_image_height(buffer);
  size_t size = 0;
  auto* data = static_cast<unsigned char*>(const_cast<void*>(arv_buffer_get_data(buffer, &size)));
  const ArvPixelFormat f = arv_buffer_get_image_pixel_format(buffer);
  auto wrap = [&](int type, std::size_t bytesPerPixel) {
    if (size < static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * bytesPerPixel)
      throw Error("a frame of " + std::to_string(size) + " bytes is too short for " + std::to_string(w) + "x" +
                  std::to_string(h));
    return cv::Mat(h, w, type, data);
  };
  cv::Mat out;
  switch (f) {
    case ARV_PIXEL_FORMAT_MONO_8: return wrap(CV_8UC1, 1).clone();
    case ARV_PIXEL_FORMAT_MONO_16: return wrap(CV_16UC1, 2).clone();
    case ARV_PIXEL_FORMAT_RGB_8_PACKED: cv::cvtColor(wrap(CV_8UC3, 3), out, cv::COLOR_RGB2BGR); return out;
    case ARV_PIXEL_FORMAT_BGR_8_PACKED: return wrap(CV_8UC3, 3).clone();
    // GenICam names a Bayer pattern by its first two pixels; OpenCV by the second row's.
    case ARV_PIXEL_FORMAT_BAYER_RG_8: cv::cvtColor(wrap(CV_8UC1, 1), out, cv::COLOR_BayerBG2BGR); return out;
    case ARV_PIXEL_FORMAT_BAYER_GR_8: cv::cvtColor(wrap(CV_8UC1, 1), out, cv::COLOR_BayerGB2BGR); return out;
    case ARV_PIXEL_FORMAT_BAYER_GB_8: cv::cvtColor(wrap(CV_8UC1, 1), out, cv::COLOR_BayerGR2BGR); return out;
    case ARV_PIXEL_FORMAT_BAYER_BG_8: cv::cvtColor(wrap(CV_8UC1, 1), out, cv::COLOR_BayerRG2BGR); return out;
    default: {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%08x", static_cast<unsigned>(f));
      throw Error(std::string("pixel format ") + hex +
                  " is not supported: set the camera to Mono8, Mono16, RGB8, BGR8 or an 8-bit Bayer format");
    }
  }
}

}  // namespace

// The camera and its stream; the destructor stops acquisition and releases them.
struct GenICamCamera::Device {
  std::string address, interface;
  int width = 0, height = 0;
  double fps = 0;
  bool latest = true;
  double exposure = 0, gain = -1;   // what the block asks for; written at the next frame
  bool settingsChanged = true;
  double exposureNow = 0, gainNow = 0;  // as the camera reports them after the last change

  ArvCamera* camera = nullptr;
  ArvStream* stream = nullptr;

  ~Device() {
    if (camera && stream) {
      GError* error = nullptr;
      arv_camera_stop_acquisition(camera, &error);  // a camera that is gone: its control timeouts
      g_clear_error(&error);
    }
    if (stream) g_object_unref(stream);
    if (camera) g_object_unref(camera);
  }

  void open() {
    GError* error = nullptr;
    GInetAddress* remote = g_inet_address_new_from_string(address.c_str());
    if (!remote) throw Error("'" + address + "' is not an IP address");
    GInetAddress* local = g_inet_address_new_from_string(interface.c_str());
    if (!local) {
      g_object_unref(remote);
      throw Error("no local address reaches the camera at " + address);
    }
    ArvDevice* device = arv_gv_device_new(local, remote, &error);
    g_object_unref(local);
    g_object_unref(remote);
    if (!device) {
      std::string why = error && error->message ? error->message : "no answer";
      g_clear_error(&error);
      throw Error("no GigE Vision camera answers at " + address + " (" + why + ")");
    }
    camera = arv_camera_new_with_device(device, &error);
    g_object_unref(device);
    check(error, "camera " + address);
    if (width > 0 && height > 0) {
      arv_camera_set_region(camera, 0, 0, width, height, &error);
      check(error, "camera " + address + ": size " + std::to_string(width) + "x" + std::to_string(height));
    }
    if (fps > 0) {
      arv_camera_set_frame_rate(camera, fps, &error);
      check(error, "camera " + address + ": frame rate");
    }
    apply();
    const std::size_t payload = arv_camera_get_payload(camera, &error);
    check(error, "camera " + address + ": payload size");
    stream = arv_camera_create_stream(camera, nullptr, nullptr, &error);
    check(error, "camera " + address + ": stream");
    for (int i = 0; i < 4; ++i) arv_stream_push_buffer(stream, arv_buffer_new_allocate(payload));
    arv_camera_start_acquisition(camera, &error);
    check(error, "camera " + address + ": start of acquisition");
  }

  // Writes the exposure and gain the block asked for, and reads back what the camera took.
  void apply() {
    if (!settingsChanged) return;
    settingsChanged = false;
    GError* error = nullptr;
    if (exposure > 0) {
      arv_camera_set_exposure_time(camera, exposure, &error);
      check(error, "camera " + address + ": exposure " + std::to_string(exposure) + " us");
    }
    if (gain >= 0) {
      arv_camera_set_gain(camera, gain, &error);
      check(error, "camera " + address + ": gain " + std::to_string(gain) + " dB");
    }
    exposureNow = arv_camera_get_exposure_time(camera, &error);
    g_clear_error(&error);
    gainNow = arv_camera_get_gain(camera, &error);
    g_clear_error(&error);
  }

  // The next complete frame, waiting at most `timeout` seconds; `ns` is when aravis received
  // it. Frames that arrive incomplete (packets lost on a busy network or machine) are given
  // back and counted in `incomplete`; the wait goes on for a whole one until the time is up.
  cv::Mat read(double timeout, std::int64_t& ns) {
    apply();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::microseconds(std::llround(timeout * 1e6));
    int lost = 0;
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::microseconds>(deadline - std::chrono::steady_clock::now());
      ArvBuffer* buffer = left.count() > 0 ? arv_stream_timeout_pop_buffer(stream, static_cast<guint64>(left.count())) : nullptr;
      if (!buffer) {
        if (lost > 0)
          throw Error("camera " + address + ": no complete frame within " + formatParam(timeout) + " s (" +
                      std::to_string(lost) + " arrived incomplete: packets lost, or a network too slow for the frame rate?)");
        throw Error("camera " + address + " sent no frame within " + formatParam(timeout) + " s (disconnected?)");
      }
      if (latest) {  // frames that queued up while the net was busy: keep the newest
        while (ArvBuffer* newer = arv_stream_try_pop_buffer(stream)) {
          arv_stream_push_buffer(stream, buffer);
          buffer = newer;
        }
      }
      struct Requeue {  // the buffer goes back to the stream however this ends
        ArvStream* s;
        ArvBuffer* b;
        ~Requeue() { arv_stream_push_buffer(s, b); }
      } requeue{stream, buffer};
      if (arv_buffer_get_status(buffer) != ARV_BUFFER_STATUS_SUCCESS) {
        ++lost;
        ++incomplete;
        continue;
      }
      ns = static_cast<std::int64_t>(arv_buffer_get_system_timestamp(buffer));
      return toMat(buffer);
    }
  }
  std::uint64_t incomplete = 0;  ///< frames given back because they arrived incomplete
};

BlockInfo GenICamCamera::describe() {
  return BlockInfo("IO/GenICamCamera",
                   "Frames from a GigE Vision (GenICam) camera through aravis, one per pass, stamped with the time "
                   "each arrived. The camera is opened by its address. Exposure and gain can be changed while the "
                   "net runs; a camera that sends nothing within 'timeout' (unplugged, switched off) fails the "
                   "block with a message instead of hanging the net.")
      .out(kImage, type::Image, "The frame: 8-bit gray (Mono8), 16-bit gray (Mono16), or BGR (RGB8, BGR8, Bayer)")
      .out(kIndex, type::Int, "The frame number, from 0")
      .out(kExposure, type::Double, "The exposure time the camera reports, in microseconds")
      .out(kGain, type::Double, "The gain the camera reports, in dB")
      .out(kCamera, type::Camera, "The camera model of 'calibration'; no value when it is not set")
      .param(ParamSpec::text("address", "").withDoc("The camera's IP address, e.g. 192.168.1.20"))
      .param(ParamSpec::text("interface", "")
                 .withDoc("The local address to reach the camera from; empty = the one the system routes to it"))
      .param(ParamSpec::integer("width", 0, 0, 65535).withDoc("Frame width in pixels; 0 = the camera's setting"))
      .param(ParamSpec::integer("height", 0, 0, 65535).withDoc("Frame height in pixels; 0 = the camera's setting"))
      .param(ParamSpec::real("fps", 0, 0, 10000, 1).withDoc("Frames per second; 0 = the camera's setting"))
      .param(ParamSpec::real("exposure", 0, 0, 1e8, 100).withDoc("Exposure time in microseconds; 0 = the camera's setting"))
      .param(ParamSpec::real("gain", -1, -1, 1000, 0.5).withDoc("Gain in dB; -1 = the camera's setting"))
      .param(ParamSpec::choice("frames", {"latest", "every"})
                 .withDoc("Which frame a pass takes when frames queued while the net was busy")
                 .withChoiceDocs({"The newest: latency stays one frame", "The oldest: every frame, none lost"}))
      .param(ParamSpec::real("timeout", 2, 0.01, 3600, 0.5)
                 .withDoc("Seconds to wait for the camera to answer and for each frame"))
      .param(Calibration::param())
      .flag(Source | Stream | Hardware);
}

std::string GenICamCamera::routeTo(const std::string& device) {
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(3956);  // GigE Vision control
  if (::inet_pton(AF_INET, device.c_str(), &to.sin_addr) != 1) return {};
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return {};
  std::string local;
  sockaddr_in me{};
  socklen_t len = sizeof me;
  // connect() on a datagram socket only chooses the route; nothing is sent.
  if (::connect(fd, reinterpret_cast<sockaddr*>(&to), sizeof to) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&me), &len) == 0) {
    char buf[INET_ADDRSTRLEN];
    if (::inet_ntop(AF_INET, &me.sin_addr, buf, sizeof buf)) local = buf;
  }
  ::close(fd);
  return local;
}

void GenICamCamera::validate(std::vector<std::string>& problems) const {
  if (param<std::string>("address").empty()) problems.push_back("parameter 'address' is empty: give the camera's IP address");
}

GenICamCamera::~GenICamCamera() { releaseWithin2s(std::move(device_)); }

void GenICamCamera::paramChanged(std::string_view name) {
  if (name == "calibration") return;  // a new model needs no reopening
  if ((name == "exposure" || name == "gain") && device_) {  // written before the next frame
    device_->exposure = param<double>("exposure");
    device_->gain = param<double>("gain");
    device_->settingsChanged = true;
    return;
  }
  reset();
}

void GenICamCamera::reset() {
  releaseWithin2s(std::move(device_));
  index_ = 0;
}

void GenICamCamera::process(ProcessContext& ctx) {
  const double timeout = param<double>("timeout");
  cv::Mat frame;
  std::int64_t ns = 0;
  try {
    if (!device_) {
      const std::string address = param<std::string>("address");
      if (address.empty()) throw Error("parameter 'address' is empty: give the camera's IP address");
      device_ = std::make_shared<Device>();
      device_->address = address;
      device_->interface = param<std::string>("interface").empty() ? routeTo(address) : param<std::string>("interface");
      device_->width = param<int>("width");
      device_->height = param<int>("height");
      device_->fps = param<double>("fps");
      device_->latest = param<std::string>("frames") == "latest";
      device_->exposure = param<double>("exposure");
      device_->gain = param<double>("gain");
      device_->open();
    }
    // aravis waits with a timeout everywhere: the frame is read on the block's own thread.
    const std::uint64_t incompleteBefore = device_->incomplete;
    frame = device_->read(timeout, ns);
    if (const std::uint64_t dropped = device_->incomplete - incompleteBefore)
      ctx.log(LogLevel::Warning, std::to_string(dropped) + (dropped == 1 ? " frame" : " frames") +
                                     " arrived incomplete (packets lost) and " + (dropped == 1 ? "was" : "were") +
                                     " dropped for the next whole one");
  } catch (...) {
    reset();  // the next pass opens the camera again
    throw;
  }
  ctx.setStamp(Stamp{ns, static_cast<std::uint64_t>(index_)});
  calibration_.output(ctx, kCamera, baseDir(), param<std::string>("calibration"), frame.size());
  ctx.out(kImage, std::move(frame));
  ctx.out<std::int64_t>(kIndex, index_++);
  ctx.out(kExposure, device_->exposureNow);
  ctx.out(kGain, device_->gainNow);
}

}  // namespace inet::capture
