// The 3D viewer with a cloud of 1,000,000 points: the time of a frame, and the time to turn a
// new cloud into vertex buffers on the GPU, each against a plain hand-written OpenGL baseline
// (one vertex buffer, a minimal shader) in the same run. Run under tests/gui/xvfb-run.sh.

#include <QApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <QTest>
#include <benchmark/benchmark.h>
#include <algorithm>
#include <cstdio>
#include <random>

#include "Compare.h"
#include "logicnet/PointCloud.h"
#include "logicnet/Types.h"
#include "view3d/View3DWindow.h"

using namespace inet;
using namespace inet::designer;

namespace {
constexpr int kW = 1280, kH = 800;

PointCloud makeCloud(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  PointCloud pc;
  pc.resize(n);
  for (auto& p : pc.points) {
    p.x = 2 * u(rng), p.y = 2 * u(rng), p.z = 0.5f + 0.5f * u(rng);
    p.r = static_cast<std::uint8_t>(128 + 127 * p.x / 2), p.g = static_cast<std::uint8_t>(128 + 127 * p.y / 2);
    p.b = static_cast<std::uint8_t>(255 * p.z);
  }
  return pc;
}

/// The baseline: its own 3.3 core context, an FBO of the widget's size, one VBO, a minimal shader.
class Baseline : protected QOpenGLFunctions_3_3_Core {
 public:
  Baseline() {
    ctx_.setFormat(View3DWindow::requestedFormat());
    ctx_.create();
    surface_.setFormat(ctx_.format());
    surface_.create();
    ctx_.makeCurrent(&surface_);
    initializeOpenGLFunctions();
    QOpenGLFramebufferObjectFormat f;
    f.setAttachment(QOpenGLFramebufferObject::Depth);
    fbo_ = std::make_unique<QOpenGLFramebufferObject>(kW, kH, f);
    prog_.addShaderFromSourceCode(QOpenGLShader::Vertex, R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec4 col;
uniform mat4 mvp;
out vec4 c;
uniform float pointSize;
void main() { gl_Position = mvp * vec4(pos, 1.0); gl_PointSize = pointSize; c = col; })");
    prog_.addShaderFromSourceCode(QOpenGLShader::Fragment, R"(#version 330 core
in vec4 c;
out vec4 frag;
void main() { frag = c; })");
    prog_.link();
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(ColorVertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ColorVertex), reinterpret_cast<void*>(12));
    glBindVertexArray(0);
    ctx_.doneCurrent();
  }
  ~Baseline() {
    ctx_.makeCurrent(&surface_);
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
    fbo_.reset();
    ctx_.doneCurrent();
  }
  /// The plain conversion of a PCL cloud into the vertex array, and its upload.
  void upload(const PointCloud& pc) {
    verts_.clear();
    verts_.reserve(pc.size());
    for (const auto& p : pc.points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
      verts_.push_back({p.x, p.y, p.z, p.r, p.g, p.b, 255});
    }
    ctx_.makeCurrent(&surface_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(verts_.size() * sizeof(ColorVertex)), verts_.data(), GL_STATIC_DRAW);
    glFinish();
    count_ = static_cast<int>(verts_.size());
    ctx_.doneCurrent();
  }
  void frame(const Eigen::Matrix4f& mvp, int count = -1, float pointSize = 2.0f) {
    ctx_.makeCurrent(&surface_);
    fbo_->bind();
    glViewport(0, 0, kW, kH);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.15f, 0.16f, 0.18f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    prog_.bind();
    glUniformMatrix4fv(prog_.uniformLocation("mvp"), 1, GL_FALSE, mvp.data());
    prog_.setUniformValue("pointSize", pointSize);
    glBindVertexArray(vao_);
    glDrawArrays(GL_POINTS, 0, count < 0 ? count_ : std::min(count, count_));
    glFinish();
    ctx_.doneCurrent();
  }

 private:
  QOpenGLContext ctx_;
  QOffscreenSurface surface_;
  std::unique_ptr<QOpenGLFramebufferObject> fbo_;
  QOpenGLShaderProgram prog_;
  unsigned vao_ = 0, vbo_ = 0;
  int count_ = 0;
  std::vector<ColorVertex> verts_;
};

View3DWindow* gView = nullptr;
Baseline* gBase = nullptr;

/// A frame at rest: range(1) is the point size in pixels.
void BM_Frame(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const float size = static_cast<float>(state.range(1));
  PointCloud pc = makeCloud(n, 1);
  gView->scene().clear();
  gView->scene().setValue("cloud", Value::make<PointCloud>(type::PointCloud, pc));
  Style st = gView->scene().layer("cloud")->style;
  st.pointSize = size;
  gView->scene().setStyle("cloud", st);
  gView->fitView();
  gView->uploadNow();
  gView->renderNow();
  gBase->upload(pc);
  const Eigen::Matrix4f mvp = gView->camera().projection(kW, kH) * gView->camera().view();
  inet::bench::compare(
      state, [&] { gView->renderNow(); }, [&] { gBase->frame(mvp, -1, size); }, static_cast<double>(n));
  state.counters["points"] = static_cast<double>(n);
  state.counters["point_size"] = size;
}

/// A frame while the view moves (orbit, pan, zoom): the cloud thinned to View3DWindow::kMovingBudget
/// points; the baseline draws as many points of the same buffer.
void BM_FrameMoving(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  PointCloud pc = makeCloud(n, 1);
  gView->scene().clear();
  gView->scene().setValue("cloud", Value::make<PointCloud>(type::PointCloud, pc));
  gView->fitView();
  gView->uploadNow();
  gView->setMoving(true);
  gView->renderNow();
  gBase->upload(pc);
  const int k = static_cast<int>((n + View3DWindow::kMovingBudget - 1) / View3DWindow::kMovingBudget);
  const int drawn = static_cast<int>((n + static_cast<std::size_t>(k) - 1) / static_cast<std::size_t>(k));
  const Eigen::Matrix4f mvp = gView->camera().projection(kW, kH) * gView->camera().view();
  inet::bench::compare(
      state, [&] { gView->renderNow(); }, [&] { gBase->frame(mvp, drawn); }, static_cast<double>(drawn));
  gView->setMoving(false);
  state.counters["points_drawn"] = drawn;
}

void BM_Upload(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  std::vector<Value> clouds;
  for (unsigned s = 0; s < 2; ++s) clouds.push_back(Value::make<PointCloud>(type::PointCloud, makeCloud(n, 10 + s)));
  gView->scene().clear();
  // Each side alternates between the two clouds on its own count: the scene skips a value it
  // shows already, so the view must get a different cloud every time to convert and upload it.
  long kView = 0, kBase = 0;
  inet::bench::compare(
      state,
      [&] {
        // A new result: the cloud to vertices (Scene3D), then to the GPU.
        gView->scene().setValue("cloud", clouds[static_cast<std::size_t>(kView++ % 2)]);
        gView->uploadNow();
      },
      [&] { gBase->upload(clouds[static_cast<std::size_t>(kBase++ % 2)].get<PointCloud>()); }, static_cast<double>(n));
  state.counters["points"] = static_cast<double>(n);
}

BENCHMARK(BM_Frame)->Args({1000000, 1})->Args({1000000, 2})->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrameMoving)->Arg(1000000)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Upload)->Arg(1000000)->UseManualTime()->Unit(benchmark::kMillisecond);
}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(View3DWindow::requestedFormat());
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  View3DWindow view;
  view.resize(kW, kH);
  view.show();
  if (!QTest::qWaitForWindowExposed(&view)) {
    std::fprintf(stderr, "the 3D view could not be shown (no display?)\n");
    return 1;
  }
  QApplication::processEvents();
  Baseline base;
  gView = &view;
  gBase = &base;
  std::printf("%s\n", qPrintable(view.glInfo()));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  gView = nullptr;
  gBase = nullptr;
  return 0;
}
