#pragma once
// The OpenGL view of the 3D viewer: OpenGL 3.3 core profile, shaders, vertex buffers. Draws
// the layers of a Scene3D (points, lines, lit triangles, textured quads), a grid in the z = 0
// plane and the world axes; orbit, pan and zoom with the mouse; picking of points by a click.
//
// A window of its own (a QOpenGLWindow, shown in the panel by a window container), not a
// QOpenGLWidget: a QOpenGLWidget makes Qt compose the whole main window with OpenGL, so that
// every repaint of every widget (the canvas, the viewers, the log) goes through the GPU, or
// through the CPU where OpenGL is software (virtual machines, remote desktops), which made the
// GUI thread busy for most of a continuous run with the 3D view merely docked.

#include <QColor>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLWindow>
#include <QVector3D>
#include <map>
#include <memory>
#include <string>

#include "view3d/OrbitCamera.h"
#include "view3d/Scene3D.h"

class QOpenGLShaderProgram;
class QTimer;

namespace inet::designer {

/// What a click found: the nearest drawn point in screen space.
struct PickResult {
  bool hit = false;
  std::string layer;
  std::size_t index = 0;          ///< index of the point in the layer's geometry
  Eigen::Vector3f position{0, 0, 0};  ///< world coordinates in m
  QColor color;
  float pixelDistance = 0;        ///< from the click to the drawn point's centre, in pixels
};

class View3DWindow : public QOpenGLWindow, protected QOpenGLFunctions_3_3_Core {
  Q_OBJECT
 public:
  View3DWindow();
  ~View3DWindow() override;

  /// The surface format the view asks for: OpenGL 3.3 core profile, 24-bit depth, no multisampling.
  static QSurfaceFormat requestedFormat();

  Scene3D& scene() { return scene_; }
  const Scene3D& scene() const { return scene_; }
  OrbitCamera& camera() { return camera_; }

  void setShowGrid(bool on);
  void setShowAxes(bool on);
  bool showGrid() const { return showGrid_; }
  bool showAxes() const { return showAxes_; }
  void setBackground(const QColor& c);

  /// Fits the view to the visible layers (to the unit cube around the origin if there are none).
  void fitView();
  void viewTop();
  void viewFront();
  void viewSide();
  /// Looks through camera layer `key`; false if there is no such layer.
  bool viewFromCamera(const std::string& key);

  /// The nearest drawn point within `radius` pixels of `at` (window coordinates).
  PickResult pick(QPoint at, float radius = 6.0f) const;
  /// Where a world point is drawn, in window coordinates (false if behind the eye).
  bool project(const Eigen::Vector3f& world, QPointF& at) const;

  /// Renders one frame now into the window's framebuffer and waits for the GPU (glFinish):
  /// for measurements. The window must be exposed.
  void renderNow();
  /// Renders the scene as it is now and returns the picture (a null image before the window was
  /// first exposed). Unlike QOpenGLWindow::grabFramebuffer, which reads a back buffer that a
  /// swap has left undefined, this draws the frame it reads.
  QImage grabFramebuffer();
  /// Uploads the buffers of changed layers now and waits for the GPU; returns the bytes sent.
  std::size_t uploadNow();
  /// While the view moves (a drag, a turn of the wheel), clouds of more than kMovingBudget points
  /// are drawn thinned to about that many (every k-th point), so that the view follows the mouse.
  static constexpr int kMovingBudget = 250000;
  void setMoving(bool on);
  bool moving() const { return moving_; }

  /// Whether the view is on the screen (its dock's tab raised). A window in a container stays
  /// "exposed" while Qt moves a hidden tab out of sight, so the panel says so: a view that is
  /// not shown draws nothing (a clear), and draws again when it is shown.
  void setShown(bool on);
  bool shown() const { return shown_; }
  /// Frames drawn with the scene (for tests).
  int framesDrawn() const { return framesDrawn_; }

  /// The OpenGL version and renderer string of the context ("" before initialisation).
  QString glInfo() const { return glInfo_; }

 signals:
  /// A click found a point: its layer, world coordinates (m) and colour.
  void pointPicked(const QString& layer, const QVector3D& position, const QColor& color);
  /// A click found nothing near.
  void pickMissed();
  /// The view changed by the mouse or a view button.
  void viewChanged();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  struct Buffer {
    unsigned vao = 0, vbo = 0;
    int count = 0;
    unsigned ebo = 0;     ///< points: indices of every k-th point, drawn while the view moves
    int sparseCount = 0;  ///< their number (0: the buffer is drawn whole even while moving)
  };
  struct GpuLayer {
    std::uint64_t version = 0;
    Buffer points, lines, triangles, transparent, quad;
    unsigned texture = 0;
  };
  /// Frees every OpenGL object (the context is about to go, or the window).
  void cleanupGL();
  void release(GpuLayer& g);
  void releaseBuffer(Buffer& b);
  std::size_t sync();  // uploads changed layers, frees removed ones
  std::size_t upload(Buffer& b, const void* bytesIn, std::size_t bytes, int count, int kind);
  void buildGrid();
  void updateClip();
  Eigen::Matrix4f viewProjection() const;

  Scene3D scene_;
  OrbitCamera camera_;
  std::map<std::string, GpuLayer> gpu_;
  Buffer grid_, axes_;
  float gridExtent_ = -1, gridStep_ = -1;
  std::unique_ptr<QOpenGLShaderProgram> colorProg_, meshProg_, texProg_;
  bool initialised_ = false;
  bool showGrid_ = true, showAxes_ = true;
  QColor background_{38, 41, 46};
  QString glInfo_;
  QPoint pressAt_, lastAt_;
  Qt::MouseButton button_ = Qt::NoButton;
  bool dragged_ = false;
  bool moving_ = false;
  bool shown_ = true;
  int framesDrawn_ = 0;
  QTimer* wheelTimer_ = nullptr;
};

}  // namespace inet::designer
