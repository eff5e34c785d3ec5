#include "view3d/View3DPanel.h"

#include <QAction>
#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QSplitter>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

#include "view3d/View3DWindow.h"

namespace inet::designer {

namespace {
QDoubleSpinBox* spin(const QString& name, double lo, double hi, double step, int decimals, const QString& suffix,
                     const QString& tip) {
  auto* s = new QDoubleSpinBox;
  s->setObjectName(name);
  s->setRange(lo, hi);
  s->setSingleStep(step);
  s->setDecimals(decimals);
  s->setSuffix(suffix);
  s->setToolTip(tip);
  s->setKeyboardTracking(false);
  return s;
}

QString colorName(const Eigen::Vector3f& c) {
  return QColor::fromRgbF(c.x(), c.y(), c.z()).name();
}
}  // namespace

View3DPanel::View3DPanel(QWidget* parent) : QWidget(parent) {
  auto* top = new QVBoxLayout(this);
  top->setContentsMargins(2, 2, 2, 2);
  top->setSpacing(2);

  auto* bar = new QToolBar;
  bar->setObjectName("view3d-toolbar");
  view_ = new View3DWindow;
  view_->setObjectName("view3d-gl");
  viewBox_ = QWidget::createWindowContainer(view_, nullptr);  // owns the window
  viewBox_->setObjectName("view3d-box");
  viewBox_->setMinimumSize(160, 120);
  viewBox_->setFocusPolicy(Qt::StrongFocus);
  QAction* fit = bar->addAction(tr("Fit"), view_, &View3DWindow::fitView);
  fit->setObjectName("view3d-fit");
  fit->setToolTip(tr("Fit the view to the visible layers"));
  bar->addAction(tr("Top"), view_, &View3DWindow::viewTop)->setToolTip(tr("Look down the z axis, x to the right"));
  bar->addAction(tr("Front"), view_, &View3DWindow::viewFront)->setToolTip(tr("Look along +y, x to the right, z up"));
  bar->addAction(tr("Side"), view_, &View3DWindow::viewSide)->setToolTip(tr("Look along -x (from the +x side), y to the right, z up"));
  auto* camButton = new QToolButton;
  camButton->setObjectName("view3d-from-camera");
  camButton->setText(tr("From camera"));
  camButton->setToolTip(tr("Look through one of the cameras of the scene"));
  camButton->setPopupMode(QToolButton::InstantPopup);
  cameraMenu_ = new QMenu(camButton);
  camButton->setMenu(cameraMenu_);
  connect(cameraMenu_, &QMenu::aboutToShow, this, &View3DPanel::refreshCameraMenu);
  bar->addWidget(camButton);
  bar->addSeparator();
  follow_ = bar->addAction(tr("Follow results"));
  follow_->setObjectName("view3d-follow");
  follow_->setCheckable(true);
  follow_->setChecked(true);
  follow_->setToolTip(tr("Fit the view when the first result arrives; later results keep the view"));
  grid_ = bar->addAction(tr("Grid"));
  grid_->setCheckable(true);
  grid_->setChecked(true);
  grid_->setToolTip(tr("Show the grid in the z = 0 plane and the world axes (x red, y green, z blue)"));
  connect(grid_, &QAction::toggled, this, [this](bool on) {
    view_->setShowGrid(on);
    view_->setShowAxes(on);
  });
  top->addWidget(bar);

  auto* split = new QSplitter(Qt::Horizontal);
  auto* side = new QWidget;
  auto* sideLayout = new QVBoxLayout(side);
  sideLayout->setContentsMargins(0, 0, 0, 0);
  list_ = new QListWidget;
  list_->setObjectName("view3d-layers");
  list_->setToolTip(tr("The layers: the check box shows or hides a layer; select one to style it"));
  sideLayout->addWidget(list_, 1);
  remove_ = new QPushButton(tr("Remove layer"));
  remove_->setObjectName("view3d-remove");
  sideLayout->addWidget(remove_);
  connect(remove_, &QPushButton::clicked, this, [this] {
    if (QString k = selectedLayer(); !k.isEmpty()) removeLayer(k);
  });

  styleBox_ = new QWidget;
  form_ = new QFormLayout(styleBox_);
  form_->setContentsMargins(0, 0, 0, 0);
  pointSize_ = spin("view3d-pointSize", 1, 32, 1, 0, tr(" px"), tr("Diameter of the points in pixels, 1..32"));
  colorMode_ = new QComboBox;
  colorMode_->setObjectName("view3d-colorMode");
  for (ColorMode m : {ColorMode::RGB, ColorMode::Depth, ColorMode::Height, ColorMode::Intensity, ColorMode::Uniform,
                      ColorMode::Cluster})
    colorMode_->addItem(toString(m), static_cast<int>(m));
  colorMode_->setToolTip(tr("RGB: the points' colours; Depth: distance from the cloud's origin; Height: z; "
                            "Intensity: grey value; Uniform: one colour; Cluster: a colour per cluster"));
  colorMap_ = new QComboBox;
  colorMap_->setObjectName("view3d-colorMap");
  for (ColorMap m : {ColorMap::Turbo, ColorMap::Jet, ColorMap::Viridis, ColorMap::Hot, ColorMap::Gray})
    colorMap_->addItem(toString(m), static_cast<int>(m));
  colorMap_->setToolTip(tr("The colour map of Depth, Height and Intensity, over the values' range"));
  color_ = new QPushButton;
  color_->setObjectName("view3d-color");
  color_->setToolTip(tr("The colour of uniform points, frusta, boxes and planes"));
  axisLength_ = spin("view3d-axisLength", 0.001, 100, 0.05, 3, tr(" m"), tr("Length of a pose's axes in m"));
  frustumDepth_ = spin("view3d-frustumDepth", 0.001, 100, 0.05, 3, tr(" m"),
                       tr("Distance of the frustum's far plane (where the image is shown) from the camera, m"));
  planeSize_ = spin("view3d-planeSize", 0.01, 1000, 0.1, 2, tr(" m"), tr("Edge length of a plane's square patch, m"));
  opacity_ = spin("view3d-opacity", 0, 1, 0.1, 2, QString(), tr("Opacity of planes and camera images, 0..1"));
  showImage_ = new QCheckBox(tr("Show image"));
  showImage_->setObjectName("view3d-showImage");
  showImage_->setToolTip(tr("Texture the camera's image on the far plane of its frustum"));
  form_->addRow(tr("Point size"), pointSize_);
  form_->addRow(tr("Colour"), colorMode_);
  form_->addRow(tr("Colour map"), colorMap_);
  form_->addRow(tr("Uniform colour"), color_);
  form_->addRow(tr("Axis length"), axisLength_);
  form_->addRow(tr("Frustum depth"), frustumDepth_);
  form_->addRow(tr("Plane size"), planeSize_);
  form_->addRow(tr("Opacity"), opacity_);
  form_->addRow(QString(), showImage_);
  sideLayout->addWidget(styleBox_);
  note_ = new QLabel;
  note_->setObjectName("view3d-note");
  note_->setWordWrap(true);
  sideLayout->addWidget(note_);
  split->addWidget(side);
  split->addWidget(viewBox_);
  split->setStretchFactor(0, 0);
  split->setStretchFactor(1, 1);
  split->setSizes({200, 600});
  top->addWidget(split, 1);

  status_ = new QLabel(tr("Click a point to see its coordinates and colour"));
  status_->setObjectName("view3d-status");
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  top->addWidget(status_);

  connect(list_, &QListWidget::currentItemChanged, this, [this] { showStyle(); });
  connect(list_, &QListWidget::itemChanged, this, [this](QListWidgetItem* it) {
    if (updating_) return;
    view_->scene().setVisible(it->data(Qt::UserRole).toString().toStdString(), it->checkState() == Qt::Checked);
    view_->update();
  });
  auto changed = [this] { applyStyle(); };
  for (QDoubleSpinBox* s : {pointSize_, axisLength_, frustumDepth_, planeSize_, opacity_})
    connect(s, &QDoubleSpinBox::valueChanged, this, changed);
  connect(colorMode_, &QComboBox::currentIndexChanged, this, changed);
  connect(colorMap_, &QComboBox::currentIndexChanged, this, changed);
  connect(showImage_, &QCheckBox::toggled, this, changed);
  connect(color_, &QPushButton::clicked, this, [this] {
    const Layer* l = view_->scene().layer(selectedLayer().toStdString());
    if (!l) return;
    QColor c = QColorDialog::getColor(QColor::fromRgbF(l->style.color.x(), l->style.color.y(), l->style.color.z()), this,
                                      tr("Layer colour"));
    if (!c.isValid()) return;
    edit([&](Style& s) { s.color = Eigen::Vector3f(c.redF(), c.greenF(), c.blueF()); });
  });
  connect(view_, &View3DWindow::pointPicked, this, [this](const QString& layer, const QVector3D& p, const QColor& c) {
    setStatus(tr("%1: x %2 m, y %3 m, z %4 m; colour R %5 G %6 B %7")
                  .arg(layer)
                  .arg(p.x(), 0, 'f', 4)
                  .arg(p.y(), 0, 'f', 4)
                  .arg(p.z(), 0, 'f', 4)
                  .arg(c.red())
                  .arg(c.green())
                  .arg(c.blue()));
  });
  connect(view_, &View3DWindow::pickMissed, this, [this] { setStatus(tr("No point near the click")); });
  showStyle();
}

View3DPanel::~View3DPanel() = default;

bool View3DPanel::canShow(const inet::Value& v) { return Scene3D::canShow(v); }

void View3DPanel::setFollow(bool on) { follow_->setChecked(on); }
bool View3DPanel::follow() const { return follow_->isChecked(); }
QString View3DPanel::statusText() const { return status_->text(); }
void View3DPanel::setStatus(const QString& text) { status_->setText(text); }

void View3DPanel::showValue(const QString& key, const inet::Value& v) {
  Scene3D& scene = view_->scene();
  const bool wasEmpty = scene.bounds().isEmpty();
  const bool isNew = !scene.layer(key.toStdString());
  if (!scene.setValue(key.toStdString(), v)) {
    setStatus(v.empty() ? tr("%1: no value to show").arg(key)
                        : tr("%1: a value of type '%2' cannot be shown in 3D").arg(key, QString::fromUtf8(v.type())));
    return;
  }
  const bool wasStale = stale_.erase(key) > 0;
  if (isNew || wasStale) refreshList();
  else if (key == selectedLayer()) showStyle();
  if (follow() && wasEmpty && !scene.bounds().isEmpty()) view_->fitView();
  view_->update();
  emit layersChanged();
}

void View3DPanel::setLayerImage(const QString& cameraKey, const inet::Value& image) {
  if (!view_->scene().setImage(cameraKey.toStdString(), image)) {
    setStatus(tr("%1: no camera layer to show an image on, or the value is not an image").arg(cameraKey));
    return;
  }
  if (cameraKey == selectedLayer()) showStyle();
  view_->update();
}

void View3DPanel::setLayerOutOfDate(const QString& key, bool on) {
  if (!view_->scene().layer(key.toStdString()) || on == layerOutOfDate(key)) return;
  if (on)
    stale_.insert(key);
  else
    stale_.erase(key);
  refreshList();
}

void View3DPanel::removeLayer(const QString& key) {
  stale_.erase(key);
  if (!view_->scene().remove(key.toStdString())) return;
  refreshList();
  view_->update();
  emit layersChanged();
}

void View3DPanel::clear() {
  stale_.clear();
  view_->scene().clear();
  refreshList();
  view_->update();
  emit layersChanged();
}

QImage View3DPanel::grabWithViews(QWidget* w) {
  QImage whole = w->grab().toImage();
  QList<View3DPanel*> panels = w->findChildren<View3DPanel*>();
  if (auto* self = qobject_cast<View3DPanel*>(w)) panels.prepend(self);
  QPainter p(&whole);
  for (View3DPanel* panel : panels) {
    if (!panel->viewBox_->isVisible() || !panel->view_->shown()) continue;
    const QImage frame = panel->view_->grabFramebuffer();
    if (!frame.isNull()) p.drawImage(QRect(panel->viewBox_->mapTo(w, QPoint(0, 0)), panel->viewBox_->size()), frame);
  }
  return whole;
}

QStringList View3DPanel::layerKeys() const {
  QStringList out;
  for (const std::string& k : view_->scene().keys()) out << QString::fromStdString(k);
  return out;
}

QString View3DPanel::selectedLayer() const {
  QListWidgetItem* it = list_->currentItem();
  return it ? it->data(Qt::UserRole).toString() : QString();
}

void View3DPanel::selectLayer(const QString& key) {
  for (int i = 0; i < list_->count(); ++i)
    if (list_->item(i)->data(Qt::UserRole).toString() == key) list_->setCurrentRow(i);
}

void View3DPanel::refreshList() {
  const QString keep = selectedLayer();
  updating_ = true;
  list_->clear();
  for (const std::string& k : view_->scene().keys()) {
    const Layer& l = *view_->scene().layer(k);
    const QString key = QString::fromStdString(k);
    auto* it = new QListWidgetItem(QString("%1 (%2)").arg(key, toString(l.kind)));
    if (stale_.count(key)) {  // greyed: not the net's current value
      it->setText(it->text() + tr(", out of date"));
      it->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
      it->setToolTip(tr("The net changed since this value was computed: run the net (F5)"));
    }
    it->setData(Qt::UserRole, QString::fromStdString(k));
    it->setFlags(it->flags() | Qt::ItemIsUserCheckable);
    it->setCheckState(l.visible ? Qt::Checked : Qt::Unchecked);
    list_->addItem(it);
  }
  updating_ = false;
  if (!keep.isEmpty()) selectLayer(keep);
  if (!list_->currentItem() && list_->count()) list_->setCurrentRow(list_->count() - 1);
  showStyle();
}

void View3DPanel::refreshCameraMenu() {
  cameraMenu_->clear();
  for (const std::string& k : view_->scene().keys()) {
    if (view_->scene().layer(k)->kind != LayerKind::Camera) continue;
    QString key = QString::fromStdString(k);
    cameraMenu_->addAction(key, this, [this, k] { view_->viewFromCamera(k); });
  }
  if (cameraMenu_->isEmpty()) cameraMenu_->addAction(tr("(no camera layer)"))->setEnabled(false);
}

void View3DPanel::showStyle() {
  const Layer* l = view_->scene().layer(selectedLayer().toStdString());
  styleBox_->setEnabled(l != nullptr);
  remove_->setEnabled(l != nullptr);
  if (!l) {
    note_->clear();
    return;
  }
  updating_ = true;
  const Style& s = l->style;
  const LayerKind k = l->kind;
  const bool points = k == LayerKind::Cloud || k == LayerKind::Clouds || k == LayerKind::Points;
  form_->setRowVisible(pointSize_, points);
  form_->setRowVisible(colorMode_, points);
  form_->setRowVisible(colorMap_, points);
  form_->setRowVisible(color_, points || k == LayerKind::Camera || k == LayerKind::Boxes || k == LayerKind::Plane);
  form_->setRowVisible(axisLength_, k == LayerKind::Pose);
  form_->setRowVisible(frustumDepth_, k == LayerKind::Camera);
  form_->setRowVisible(planeSize_, k == LayerKind::Plane);
  form_->setRowVisible(opacity_, k == LayerKind::Plane || k == LayerKind::Camera);
  form_->setRowVisible(showImage_, k == LayerKind::Camera);
  pointSize_->setValue(s.pointSize);
  colorMode_->setCurrentIndex(colorMode_->findData(static_cast<int>(s.colorMode)));
  colorMap_->setCurrentIndex(colorMap_->findData(static_cast<int>(s.colorMap)));
  color_->setText(colorName(s.color));
  color_->setStyleSheet(QString("background-color: %1").arg(colorName(s.color)));
  axisLength_->setValue(s.axisLength);
  frustumDepth_->setValue(s.frustumDepth);
  planeSize_->setValue(s.planeSize);
  opacity_->setValue(s.opacity);
  showImage_->setChecked(s.showImage);
  note_->setText(QString::fromStdString(l->note));
  updating_ = false;
}

void View3DPanel::edit(const std::function<void(Style&)>& change) {
  const std::string key = selectedLayer().toStdString();
  const Layer* l = view_->scene().layer(key);
  if (!l) return;
  Style s = l->style;
  change(s);
  view_->scene().setStyle(key, s);
  showStyle();
  view_->update();
}

void View3DPanel::applyStyle() {
  if (updating_) return;
  edit([this](Style& s) {
    s.pointSize = static_cast<float>(pointSize_->value());
    s.colorMode = static_cast<ColorMode>(colorMode_->currentData().toInt());
    s.colorMap = static_cast<ColorMap>(colorMap_->currentData().toInt());
    s.axisLength = static_cast<float>(axisLength_->value());
    s.frustumDepth = static_cast<float>(frustumDepth_->value());
    s.planeSize = static_cast<float>(planeSize_->value());
    s.opacity = static_cast<float>(opacity_->value());
    s.showImage = showImage_->isChecked();
  });
}

}  // namespace inet::designer
