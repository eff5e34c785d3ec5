#include "view3d/View3DWindow.h"

#include <QImage>
#include <QMouseEvent>
#include <QOpenGLShaderProgram>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "logicnet/CameraModel.h"

namespace inet::designer {

namespace {

const char* kColorVs = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec4 col;
uniform mat4 mvp;
uniform float pointSize;
uniform float opacity;
out vec4 vcol;
void main() {
  gl_Position = mvp * vec4(pos, 1.0);
  gl_PointSize = pointSize;
  vcol = vec4(col.rgb, col.a * opacity);
})";

const char* kColorFs = R"(#version 330 core
in vec4 vcol;
uniform bool roundPoints;
out vec4 frag;
void main() {
  if (roundPoints) {
    vec2 c = gl_PointCoord - vec2(0.5);
    if (dot(c, c) > 0.25) discard;
  }
  frag = vcol;
})";

const char* kMeshVs = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 col;
uniform mat4 mvp;
out vec3 vnormal;
out vec4 vcol;
void main() {
  gl_Position = mvp * vec4(pos, 1.0);
  vnormal = normal;
  vcol = col;
})";

const char* kMeshFs = R"(#version 330 core
in vec3 vnormal;
in vec4 vcol;
uniform vec3 lightDir;
uniform bool lit;
uniform float opacity;
out vec4 frag;
void main() {
  float l = 1.0;
  if (lit) {
    vec3 n = normalize(vnormal);
    l = 0.35 + 0.65 * abs(dot(n, lightDir));
  }
  frag = vec4(vcol.rgb * l, vcol.a * opacity);
})";

const char* kTexVs = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec2 uv;
uniform mat4 mvp;
out vec2 vuv;
void main() {
  gl_Position = mvp * vec4(pos, 1.0);
  vuv = uv;
})";

const char* kTexFs = R"(#version 330 core
in vec2 vuv;
uniform sampler2D image;
out vec4 frag;
void main() { frag = texture(image, vuv); })";

enum Kind { kColor = 0, kMesh = 1, kQuad = 2 };

/// A "nice" step (1, 2 or 5 times a power of ten) of at least x.
float niceStep(float x) {
  float p = std::pow(10.0f, std::floor(std::log10(std::max(x, 1e-6f))));
  for (float m : {1.0f, 2.0f, 5.0f, 10.0f})
    if (m * p >= x) return m * p;
  return 10 * p;
}

std::unique_ptr<QOpenGLShaderProgram> makeProgram(const char* vs, const char* fs, QString& log) {
  auto p = std::make_unique<QOpenGLShaderProgram>();
  if (!p->addShaderFromSourceCode(QOpenGLShader::Vertex, vs) || !p->addShaderFromSourceCode(QOpenGLShader::Fragment, fs) ||
      !p->link()) {
    log += p->log();
    return nullptr;
  }
  return p;
}

}  // namespace

QSurfaceFormat View3DWindow::requestedFormat() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 3);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setDepthBufferSize(24);
  f.setSamples(0);
  return f;
}

View3DWindow::View3DWindow() : QOpenGLWindow(QOpenGLWindow::NoPartialUpdate) {
  setFormat(requestedFormat());
  setMinimumSize(QSize(160, 120));
  wheelTimer_ = new QTimer(this);
  wheelTimer_->setSingleShot(true);
  wheelTimer_->setInterval(250);
  connect(wheelTimer_, &QTimer::timeout, this, [this] {
    if (button_ == Qt::NoButton) setMoving(false);
  });
}

void View3DWindow::setMoving(bool on) {
  if (moving_ == on) return;
  moving_ = on;
  update();
}

View3DWindow::~View3DWindow() {
  if (context()) disconnect(context(), nullptr, this, nullptr);
  cleanupGL();
}

void View3DWindow::cleanupGL() {
  if (!initialised_) return;
  makeCurrent();
  for (auto& [k, g] : gpu_) release(g);
  gpu_.clear();
  releaseBuffer(grid_);
  releaseBuffer(axes_);
  gridExtent_ = -1;
  colorProg_.reset();
  meshProg_.reset();
  texProg_.reset();
  initialised_ = false;
  doneCurrent();
}

void View3DWindow::setShowGrid(bool on) {
  showGrid_ = on;
  update();
}
void View3DWindow::setShowAxes(bool on) {
  showAxes_ = on;
  update();
}
void View3DWindow::setBackground(const QColor& c) {
  background_ = c;
  update();
}

void View3DWindow::initializeGL() {
  if (!initializeOpenGLFunctions()) {
    glInfo_ = "OpenGL 3.3 core profile is not available";
    qWarning("3D view: %s", qPrintable(glInfo_));
    return;
  }
  QString log;
  colorProg_ = makeProgram(kColorVs, kColorFs, log);
  meshProg_ = makeProgram(kMeshVs, kMeshFs, log);
  texProg_ = makeProgram(kTexVs, kTexFs, log);
  if (!colorProg_ || !meshProg_ || !texProg_) {
    glInfo_ = "3D view shaders failed: " + log;
    qWarning("%s", qPrintable(glInfo_));
    return;
  }
  glInfo_ = QString("OpenGL %1, %2")
                .arg(reinterpret_cast<const char*>(glGetString(GL_VERSION)),
                     reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  glEnable(GL_PROGRAM_POINT_SIZE);
  glEnable(GL_DEPTH_TEST);
  initialised_ = true;
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &View3DWindow::cleanupGL, Qt::UniqueConnection);
}

void View3DWindow::resizeGL(int, int) {}

void View3DWindow::releaseBuffer(Buffer& b) {
  if (b.vbo) glDeleteBuffers(1, &b.vbo);
  if (b.ebo) glDeleteBuffers(1, &b.ebo);
  if (b.vao) glDeleteVertexArrays(1, &b.vao);
  b = Buffer();
}

void View3DWindow::release(GpuLayer& g) {
  releaseBuffer(g.points);
  releaseBuffer(g.lines);
  releaseBuffer(g.triangles);
  releaseBuffer(g.transparent);
  releaseBuffer(g.quad);
  if (g.texture) glDeleteTextures(1, &g.texture);
  g.texture = 0;
}

std::size_t View3DWindow::upload(Buffer& b, const void* bytesIn, std::size_t bytes, int count, int kind) {
  if (count == 0) {
    releaseBuffer(b);
    return 0;
  }
  if (!b.vao) {
    glGenVertexArrays(1, &b.vao);
    glGenBuffers(1, &b.vbo);
    glBindVertexArray(b.vao);
    glBindBuffer(GL_ARRAY_BUFFER, b.vbo);
    if (kind == kColor) {
      glEnableVertexAttribArray(0);
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(ColorVertex), nullptr);
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ColorVertex),
                            reinterpret_cast<void*>(offsetof(ColorVertex, r)));
    } else if (kind == kMesh) {
      glEnableVertexAttribArray(0);
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), nullptr);
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<void*>(offsetof(MeshVertex, nx)));
      glEnableVertexAttribArray(2);
      glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(MeshVertex),
                            reinterpret_cast<void*>(offsetof(MeshVertex, r)));
    } else {
      glEnableVertexAttribArray(0);
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, b.vbo);
  // New storage each time: the driver need not wait for frames still using the old one.
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), bytesIn, GL_STATIC_DRAW);
  b.count = count;
  b.sparseCount = 0;
  if (kind == kColor && count > kMovingBudget) {
    // Every k-th point, for the frames drawn while the view moves.
    const int k = (count + kMovingBudget - 1) / kMovingBudget;
    std::vector<unsigned> idx;
    idx.reserve(static_cast<std::size_t>(count / k + 1));
    for (int i = 0; i < count; i += k) idx.push_back(static_cast<unsigned>(i));
    if (!b.ebo) glGenBuffers(1, &b.ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.ebo);  // recorded in the vertex array
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(unsigned)), idx.data(), GL_STATIC_DRAW);
    b.sparseCount = static_cast<int>(idx.size());
    bytes += idx.size() * sizeof(unsigned);
  }
  glBindVertexArray(0);
  return bytes;
}

std::size_t View3DWindow::sync() {
  std::size_t sent = 0;
  for (auto it = gpu_.begin(); it != gpu_.end();) {
    if (!scene_.layer(it->first)) {
      release(it->second);
      it = gpu_.erase(it);
    } else {
      ++it;
    }
  }
  for (const std::string& key : scene_.keys()) {
    const Layer& l = *scene_.layer(key);
    GpuLayer& g = gpu_[key];
    if (g.version == l.version) continue;
    const Geometry& geo = l.geometry;
    sent += upload(g.points, geo.points.data(), geo.points.size() * sizeof(ColorVertex), static_cast<int>(geo.points.size()), kColor);
    sent += upload(g.lines, geo.lines.data(), geo.lines.size() * sizeof(ColorVertex), static_cast<int>(geo.lines.size()), kColor);
    sent += upload(g.triangles, geo.triangles.data(), geo.triangles.size() * sizeof(MeshVertex),
                   static_cast<int>(geo.triangles.size()), kMesh);
    sent += upload(g.transparent, geo.transparent.data(), geo.transparent.size() * sizeof(MeshVertex),
                   static_cast<int>(geo.transparent.size()), kMesh);
    if (geo.hasQuad && !geo.quad.rgba.empty()) {
      const auto& c = geo.quad.corners;
      const float uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      float v[20];
      for (int i = 0; i < 4; ++i) {
        v[5 * i] = c[i].x(), v[5 * i + 1] = c[i].y(), v[5 * i + 2] = c[i].z();
        v[5 * i + 3] = uv[i][0], v[5 * i + 4] = uv[i][1];
      }
      sent += upload(g.quad, v, sizeof(v), 4, kQuad);
      if (!g.texture) glGenTextures(1, &g.texture);
      glBindTexture(GL_TEXTURE_2D, g.texture);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      const cv::Mat& img = geo.quad.rgba;
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.cols, img.rows, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data);
      glGenerateMipmap(GL_TEXTURE_2D);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      sent += img.total() * 4;
    } else {
      releaseBuffer(g.quad);
      if (g.texture) glDeleteTextures(1, &g.texture);
      g.texture = 0;
    }
    g.version = l.version;
  }
  return sent;
}

void View3DWindow::buildGrid() {
  Eigen::AlignedBox3f b = scene_.bounds();
  float extent = 1.0f;
  if (!b.isEmpty()) {
    float r = std::max({std::abs(b.min().x()), std::abs(b.max().x()), std::abs(b.min().y()), std::abs(b.max().y())});
    extent = std::max(extent, r * 1.2f);
  }
  float step = niceStep(extent / 10.0f);
  extent = std::ceil(extent / step) * step;
  if (extent == gridExtent_ && step == gridStep_ && grid_.vao) return;
  gridExtent_ = extent;
  gridStep_ = step;
  std::vector<ColorVertex> lines;
  int n = static_cast<int>(std::lround(extent / step));
  for (int i = -n; i <= n; ++i) {
    float t = static_cast<float>(i) * step;
    std::uint8_t shade = (i % 5 == 0) ? 110 : 75;
    ColorVertex a, c;
    a.r = a.g = a.b = c.r = c.g = c.b = shade;
    a.x = t, a.y = -extent, c.x = t, c.y = extent;
    lines.push_back(a), lines.push_back(c);
    a.x = -extent, a.y = t, c.x = extent, c.y = t;
    lines.push_back(a), lines.push_back(c);
  }
  upload(grid_, lines.data(), lines.size() * sizeof(ColorVertex), static_cast<int>(lines.size()), kColor);
  std::vector<ColorVertex> axes;
  scene3d::appendFrame(Eigen::Isometry3f::Identity(), step, axes);
  upload(axes_, axes.data(), axes.size() * sizeof(ColorVertex), static_cast<int>(axes.size()), kColor);
}

void View3DWindow::updateClip() {
  Eigen::AlignedBox3f b = scene_.bounds();
  if (b.isEmpty()) b = Eigen::AlignedBox3f(Eigen::Vector3f(-1, -1, -1), Eigen::Vector3f(1, 1, 1));
  b.extend(Eigen::Vector3f(-gridExtent_, -gridExtent_, 0));
  b.extend(Eigen::Vector3f(gridExtent_, gridExtent_, 0));
  float radius = 0.5f * b.diagonal().norm();
  float d = (b.center() - camera_.eye()).norm();
  float farZ = d + radius * 1.5f + 1.0f;
  float nearZ = std::max(farZ * 1e-5f, std::max(d - radius * 1.5f, 0.0f) * 0.5f);
  camera_.setClip(std::max(nearZ, 1e-3f), farZ);
}

Eigen::Matrix4f View3DWindow::viewProjection() const {
  return camera_.projection(width(), height()) * camera_.view();
}

void View3DWindow::setShown(bool on) {
  if (on == shown_) return;
  shown_ = on;
  if (on) update();
}

void View3DWindow::paintGL() {
  glClearColor(background_.redF(), background_.greenF(), background_.blueF(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!initialised_ || !shown_) return;
  ++framesDrawn_;
  sync();
  buildGrid();
  updateClip();
  const qreal dpr = devicePixelRatio();
  glViewport(0, 0, static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  const Eigen::Matrix4f mvp = viewProjection();

  colorProg_->bind();
  colorProg_->setUniformValue("roundPoints", false);
  colorProg_->setUniformValue("opacity", 1.0f);
  colorProg_->setUniformValue("pointSize", 1.0f);
  glUniformMatrix4fv(colorProg_->uniformLocation("mvp"), 1, GL_FALSE, mvp.data());
  auto drawBuffer = [this](const Buffer& b, unsigned mode) {
    if (!b.vao || !b.count) return;
    glBindVertexArray(b.vao);
    glDrawArrays(mode, 0, b.count);
  };
  if (showGrid_) drawBuffer(grid_, GL_LINES);
  if (showAxes_) drawBuffer(axes_, GL_LINES);

  const std::vector<std::string> keys = scene_.keys();
  // Opaque: lit triangles, lines, points.
  meshProg_->bind();
  glUniformMatrix4fv(meshProg_->uniformLocation("mvp"), 1, GL_FALSE, mvp.data());
  // A head light: from the eye along the viewing direction.
  Eigen::Vector3f light = camera_.view().block<1, 3>(2, 0).transpose().normalized();
  meshProg_->setUniformValue("lightDir", QVector3D(light.x(), light.y(), light.z()));
  meshProg_->setUniformValue("lit", true);
  meshProg_->setUniformValue("opacity", 1.0f);
  for (const std::string& k : keys) {
    const Layer& l = *scene_.layer(k);
    if (l.visible) drawBuffer(gpu_[k].triangles, GL_TRIANGLES);
  }
  colorProg_->bind();
  for (const std::string& k : keys) {
    const Layer& l = *scene_.layer(k);
    if (!l.visible) continue;
    colorProg_->setUniformValue("opacity", 1.0f);
    colorProg_->setUniformValue("roundPoints", false);
    drawBuffer(gpu_[k].lines, GL_LINES);
    colorProg_->setUniformValue("pointSize", static_cast<float>(l.style.pointSize * dpr));
    colorProg_->setUniformValue("roundPoints", l.style.pointSize >= 4.0f);
    const Buffer& pts = gpu_[k].points;
    if (moving_ && pts.sparseCount > 0) {
      glBindVertexArray(pts.vao);
      glDrawElements(GL_POINTS, pts.sparseCount, GL_UNSIGNED_INT, nullptr);
    } else {
      drawBuffer(pts, GL_POINTS);
    }
  }
  // Transparent: planes and camera images, blended, without writing depth.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  meshProg_->bind();
  meshProg_->setUniformValue("lit", false);
  for (const std::string& k : keys) {
    const Layer& l = *scene_.layer(k);
    if (l.visible) drawBuffer(gpu_[k].transparent, GL_TRIANGLES);
  }
  texProg_->bind();
  glUniformMatrix4fv(texProg_->uniformLocation("mvp"), 1, GL_FALSE, mvp.data());
  texProg_->setUniformValue("image", 0);
  glActiveTexture(GL_TEXTURE0);
  for (const std::string& k : keys) {
    const Layer& l = *scene_.layer(k);
    const GpuLayer& g = gpu_[k];
    if (!l.visible || !g.texture) continue;
    glBindTexture(GL_TEXTURE_2D, g.texture);
    drawBuffer(g.quad, GL_TRIANGLE_FAN);
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  texProg_->release();
}

void View3DWindow::renderNow() {
  if (!isValid()) return;
  makeCurrent();
  glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
  paintGL();
  glFinish();
  doneCurrent();
}

QImage View3DWindow::grabFramebuffer() {
  if (!isValid()) return {};
  makeCurrent();
  glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
  paintGL();
  const qreal dpr = devicePixelRatio();
  const int w = static_cast<int>(width() * dpr), h = static_cast<int>(height() * dpr);
  QImage img(w, h, QImage::Format_RGBA8888);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.bits());
  doneCurrent();
  img = img.mirrored();  // OpenGL's rows go up
  img.setDevicePixelRatio(dpr);
  return img.convertToFormat(QImage::Format_RGB32);
}

std::size_t View3DWindow::uploadNow() {
  if (!initialised_) return 0;
  makeCurrent();
  std::size_t n = sync();
  glFinish();
  doneCurrent();
  return n;
}

bool View3DWindow::project(const Eigen::Vector3f& world, QPointF& at) const {
  Eigen::Vector4f c = viewProjection() * world.homogeneous();
  if (!(c.w() > 0)) return false;
  float x = c.x() / c.w(), y = c.y() / c.w();
  // Window coordinates with pixel centres at integers (OpenCV's convention).
  at = QPointF((x + 1) * 0.5 * width() - 0.5, (1 - y) * 0.5 * height() - 0.5);
  return true;
}

PickResult View3DWindow::pick(QPoint at, float radius) const {
  PickResult best;
  const Eigen::Matrix4f M = viewProjection();
  const float W = static_cast<float>(width()), H = static_cast<float>(height());
  const float px = static_cast<float>(at.x()), py = static_cast<float>(at.y());
  float bestD2 = std::numeric_limits<float>::infinity(), bestDepth = bestD2;
  for (const std::string& key : scene_.keys()) {
    const Layer& l = *scene_.layer(key);
    if (!l.visible) continue;
    const float r = std::max(radius, l.style.pointSize * 0.5f + 1.0f);
    const float r2 = r * r;
    const auto& pts = l.geometry.points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const ColorVertex& p = pts[i];
      Eigen::Vector4f c = M * Eigen::Vector4f(p.x, p.y, p.z, 1.0f);
      if (!(c.w() > 0)) continue;
      float iw = 1.0f / c.w();
      float z = c.z() * iw;
      if (z < -1 || z > 1) continue;
      float sx = (c.x() * iw + 1) * 0.5f * W - 0.5f, sy = (1 - c.y() * iw) * 0.5f * H - 0.5f;
      float d2 = (sx - px) * (sx - px) + (sy - py) * (sy - py);
      if (d2 > r2) continue;
      if (d2 < bestD2 - 0.25f || (d2 <= bestD2 + 0.25f && z < bestDepth)) {
        bestD2 = d2;
        bestDepth = z;
        best.hit = true;
        best.layer = key;
        best.index = i;
        best.position = Eigen::Vector3f(p.x, p.y, p.z);
        best.color = QColor(p.r, p.g, p.b, p.a);
      }
    }
  }
  if (best.hit) best.pixelDistance = std::sqrt(bestD2);
  return best;
}

void View3DWindow::fitView() {
  Eigen::AlignedBox3f b = scene_.bounds();
  if (b.isEmpty()) b = Eigen::AlignedBox3f(Eigen::Vector3f(-0.5f, -0.5f, 0), Eigen::Vector3f(0.5f, 0.5f, 0.5f));
  camera_.fit(b, static_cast<float>(width()) / static_cast<float>(std::max(height(), 1)));
  update();
  emit viewChanged();
}
void View3DWindow::viewTop() {
  camera_.viewTop();
  update();
  emit viewChanged();
}
void View3DWindow::viewFront() {
  camera_.viewFront();
  update();
  emit viewChanged();
}
void View3DWindow::viewSide() {
  camera_.viewSide();
  update();
  emit viewChanged();
}

bool View3DWindow::viewFromCamera(const std::string& key) {
  const Layer* l = scene_.layer(key);
  if (!l || l->kind != LayerKind::Camera) return false;
  camera_.setFromCamera(l->value.get<CameraModel>());
  update();
  emit viewChanged();
  return true;
}

void View3DWindow::mousePressEvent(QMouseEvent* e) {
  pressAt_ = lastAt_ = e->position().toPoint();
  button_ = e->button();
  dragged_ = false;
  e->accept();
}

void View3DWindow::mouseMoveEvent(QMouseEvent* e) {
  if (button_ == Qt::NoButton) return;
  QPoint p = e->position().toPoint();
  if ((p - pressAt_).manhattanLength() > 3) dragged_ = true;
  if (!dragged_) return;
  moving_ = true;
  QPoint d = p - lastAt_;
  lastAt_ = p;
  const bool panning = button_ == Qt::RightButton || button_ == Qt::MiddleButton ||
                       (button_ == Qt::LeftButton && (e->modifiers() & Qt::ShiftModifier));
  if (panning)
    camera_.pan(static_cast<float>(d.x()), static_cast<float>(d.y()), height());
  else if (button_ == Qt::LeftButton)
    camera_.orbit(static_cast<float>(d.x()), static_cast<float>(d.y()), height());
  update();
  emit viewChanged();
}

void View3DWindow::mouseReleaseEvent(QMouseEvent* e) {
  if (button_ == Qt::LeftButton && !dragged_) {
    PickResult r = pick(e->position().toPoint());
    if (r.hit)
      emit pointPicked(QString::fromStdString(r.layer), QVector3D(r.position.x(), r.position.y(), r.position.z()),
                       r.color);
    else
      emit pickMissed();
  }
  button_ = Qt::NoButton;
  if (moving_) {
    moving_ = false;
    update();  // the full cloud again
  }
}

void View3DWindow::wheelEvent(QWheelEvent* e) {
  float steps = static_cast<float>(e->angleDelta().y()) / 120.0f;
  if (steps == 0) return;
  camera_.zoom(std::pow(0.85f, steps));
  moving_ = true;
  wheelTimer_->start();
  update();
  emit viewChanged();
  e->accept();
}

}  // namespace inet::designer
