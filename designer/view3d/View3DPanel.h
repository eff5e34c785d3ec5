#pragma once
// The 3D viewer panel for a dock: a tool bar (fit, top, front, side, the view from a camera,
// follow results, grid), the list of layers with the style of the selected one, the OpenGL
// view and a status line with the picked point.

#include <QImage>
#include <QStringList>
#include <functional>
#include <set>
#include <QWidget>

#include "logicnet/Value.h"

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QListWidget;
class QListWidgetItem;
class QMenu;
class QPushButton;
class QToolButton;

namespace inet::designer {

class View3DWindow;
struct Style;

class View3DPanel : public QWidget {
  Q_OBJECT
 public:
  explicit View3DPanel(QWidget* parent = nullptr);
  ~View3DPanel() override;

  /// True for the payloads the 3D view draws (point clouds, clusters, poses, camera models,
  /// robot models, boxes and point matrices, plane coefficients).
  static bool canShow(const inet::Value& v);
  /// Adds layer `key` or replaces its value, keeping its style and visibility. Values that
  /// cannot be shown are refused (the scene stays as it was, the status line says why).
  void showValue(const QString& key, const inet::Value& v);
  /// Textures `image` on the far plane of camera layer `cameraKey` (empty value: removes it).
  void setLayerImage(const QString& cameraKey, const inet::Value& image);
  void removeLayer(const QString& key);
  void clear();
  /// Marks layer `key` as out of date (its port's value is not the net's current one): it stays
  /// drawn, listed greyed with "out of date". showValue() of the layer takes the mark away.
  void setLayerOutOfDate(const QString& key, bool on);
  bool layerOutOfDate(const QString& key) const { return stale_.count(key) > 0; }
  QStringList layerKeys() const;
  View3DWindow* view() { return view_; }
  /// The widget that holds the view's window in the panel.
  QWidget* viewBox() const { return viewBox_; }
  /// The panel as it looks: the widgets with the 3D view's frame drawn into its place (a widget's
  /// grab() leaves the place of a window empty).
  QImage snapshot() { return grabWithViews(this); }
  /// `w` as it looks (w->grab()), with the frame of every visible 3D view inside it drawn in.
  static QImage grabWithViews(QWidget* w);

  /// Follow results: the view is fitted when the first layer arrives.
  void setFollow(bool on);
  bool follow() const;
  /// The status line's text (the picked point, or why a value was refused).
  QString statusText() const;
  /// The style editors' panel of the selected layer, and the layer list (for tests).
  QListWidget* layerList() const { return list_; }
  QString selectedLayer() const;
  void selectLayer(const QString& key);

 signals:
  void layersChanged();

 private:
  void refreshList();
  void refreshCameraMenu();
  void showStyle();
  void applyStyle();
  void setStatus(const QString& text);
  void edit(const std::function<void(Style&)>& change);

  View3DWindow* view_ = nullptr;
  QWidget* viewBox_ = nullptr;
  QListWidget* list_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* note_ = nullptr;
  QAction* follow_ = nullptr;
  QAction* grid_ = nullptr;
  QMenu* cameraMenu_ = nullptr;
  QWidget* styleBox_ = nullptr;
  QFormLayout* form_ = nullptr;
  QDoubleSpinBox *pointSize_ = nullptr, *axisLength_ = nullptr, *frustumDepth_ = nullptr, *planeSize_ = nullptr,
                 *opacity_ = nullptr;
  QComboBox *colorMode_ = nullptr, *colorMap_ = nullptr;
  QPushButton* color_ = nullptr;
  QCheckBox* showImage_ = nullptr;
  QPushButton* remove_ = nullptr;
  bool updating_ = false;
  std::set<QString> stale_;  // the layers out of date
};

}  // namespace inet::designer
