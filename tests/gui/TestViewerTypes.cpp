// Types of a plug-in's own in the Designer: a type registered with views (Types.h) is shown by
// the 2D viewer and the 3D scene through them alone, as the built-in types are. The pictures are
// checked against plain OpenCV on the same data, the tables against the payload.

#include <QLabel>
#include <QPlainTextEdit>
#include <QTableWidget>
#include <QTest>
#include <memory>
#include <opencv2/imgproc.hpp>

#include "GuiTestMain.h"
#include "GuiTestSupport.h"
#include "PlotWidget.h"
#include "ViewerWidget.h"
#include "logicnet/Payloads.h"
#include "logicnet/Pose.h"
#include "logicnet/Types.h"
#include "view3d/Scene3D.h"

using namespace inet;
using namespace inet::designer;
using inet::designer::test::shot;

namespace {
/// Payloads known only to this test, as a plug-in's would be.
struct Grid {
  int cells = 0;  ///< a chessboard of cells x cells squares of 8 pixels
};
struct Marks {
  std::vector<cv::Rect> boxes;
};
struct Anchor {
  double x = 0, y = 0, z = 0;
};

cv::Mat chessboard(int cells) {
  cv::Mat m(cells * 8, cells * 8, CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < cells; ++r)
    for (int c = 0; c < cells; ++c)
      if ((r + c) % 2) m(cv::Rect(c * 8, r * 8, 8, 8)).setTo(200);
  return m;
}

cv::Mat asMat(const QImage& q) {
  if (q.isNull() || q.format() != QImage::Format_RGB888) return {};
  return cv::Mat(q.height(), q.width(), CV_8UC3, const_cast<uchar*>(q.constBits()), static_cast<size_t>(q.bytesPerLine()));
}

void registerTestTypes() {
  auto& reg = TypeRegistry::instance();
  TypeInfo grid{"test.grid", "Grid", "#123456", "a chessboard drawn from its cell count", {}};
  grid.describe = [](const Value& v) { return std::to_string(v.get<Grid>().cells) + " cells"; };
  grid.views = {{viewkind::Image, [](const Value& v) { return Value::make<cv::Mat>(type::Image, chessboard(v.get<Grid>().cells)); }}};
  reg.add(grid);

  TypeInfo marks{"test.marks", "Marks", "#654321", "boxes to draw", {}};
  marks.views = {{viewkind::Shapes, [](const Value& v) {
                    Overlay o;
                    o.rects = v.get<Marks>().boxes;
                    o.count = o.rects.size();
                    return Value::make<Overlay>(type::Any, o);
                  }}};
  reg.add(marks);

  TypeInfo series{"test.series", "Series", "#224466", "measurements over time", {}};
  series.views = {{viewkind::Table, [](const Value& v) {
                     Table t;
                     t.columns = {"time", "level"};
                     for (std::size_t i = 0; i < v.get<Numbers>().size(); ++i)
                       t.rows.push_back({static_cast<double>(i) * 0.5, v.get<Numbers>()[i]});
                     t.plotColumn = 1;
                     return Value::make<Table>(type::Table, t);
                   }}};
  reg.add(series);

  TypeInfo note{"test.note", "Note", "#335577", "a note", {}};
  note.views = {{viewkind::Text, [](const Value& v) { return Value::make<std::string>(type::String, "note: " + v.get<std::string>()); }}};
  reg.add(note);

  reg.add({"test.opaque", "Opaque", "#446688", "a type that says only what it is", {},
           [](const Value&) { return std::string("an opaque thing"); }});

  TypeInfo anchor{"test.anchor", "Anchor", "#557799", "a point in space", {}};
  anchor.views = {{viewkind::Frame, [](const Value& v) {
                     Pose p = Pose::Identity();
                     p.translation() = Eigen::Vector3d(v.get<Anchor>().x, v.get<Anchor>().y, v.get<Anchor>().z);
                     return Value::make<Pose>(type::Pose, p);
                   }}};
  reg.add(anchor);
}
}  // namespace

class ViewerTypesGui : public QObject {
  Q_OBJECT
  std::unique_ptr<ViewerWidget> v_;

 private slots:
  void initTestCase() { registerTestTypes(); }
  void init() {
    v_ = std::make_unique<ViewerWidget>();
    v_->resize(800, 600);
    v_->QWidget::show();
    QVERIFY(QTest::qWaitForWindowExposed(v_.get()));
  }
  void cleanup() { v_.reset(); }

  void aTypeShownAsAnImage() {
    QVERIFY(v_->show("g.grid", Value::make<Grid>("test.grid", Grid{6})));
    QCOMPARE(v_->page(), ViewerWidget::Page::Image);
    QVERIFY(v_->title().contains("6 cells"));
    cv::Mat want;
    cv::cvtColor(chessboard(6), want, cv::COLOR_GRAY2RGB);
    const cv::Mat got = asMat(v_->image());
    QCOMPARE(got.size(), want.size());
    QCOMPARE(cv::norm(got, want, cv::NORM_INF), 0.0);
    shot(v_.get(), "viewer-type-image");
  }

  void aTypeShownAsShapes() {
    const Marks m{{{5, 6, 20, 10}, {30, 40, 12, 12}}};
    QVERIFY(v_->show("m.marks", Value::make<Marks>("test.marks", m)));
    QCOMPARE(v_->page(), ViewerWidget::Page::Image);
    QVERIFY2(v_->infoLabel()->text().contains("2 test.marks drawn (no image)"), qPrintable(v_->infoLabel()->text()));
    // On a black canvas that holds them: exactly cv::rectangle of the overlay colour.
    const cv::Mat got = asMat(v_->image());
    QVERIFY(!got.empty());
    cv::Mat want(got.size(), CV_8UC3, cv::Scalar::all(0));
    const QColor c = ViewerWidget::overlayColour();
    for (const auto& r : m.boxes)
      cv::rectangle(want, r, cv::Scalar(c.red(), c.green(), c.blue()), ViewerWidget::overlayThickness(QSize(want.cols, want.rows)));
    QCOMPARE(cv::norm(got, want, cv::NORM_INF), 0.0);
  }

  void aTypeShownAsATableWithAPlot() {
    const Numbers levels{3, 1, 4, 1, 5};
    QVERIFY(v_->show("s.series", Value::make<Numbers>("test.series", levels)));
    QCOMPARE(v_->page(), ViewerWidget::Page::Table);
    QTableWidget* t = v_->table();
    QCOMPARE(t->rowCount(), 5);
    QCOMPARE(t->columnCount(), 2);
    QCOMPARE(t->horizontalHeaderItem(1)->text(), QString("level"));
    QCOMPARE(t->item(4, 0)->data(Qt::UserRole).toDouble(), 2.0);
    QCOMPARE(t->item(2, 1)->data(Qt::UserRole).toDouble(), 4.0);
    PlotWidget* plot = nullptr;
    for (auto* p : v_->findChildren<PlotWidget*>())
      if (p != v_->plot()) plot = p;
    QVERIFY(plot && plot->isVisible());
    QCOMPARE(plot->series(), std::vector<double>(levels.begin(), levels.end()));
    QVERIFY2(v_->infoLabel()->text().contains("level 1 .. 5 over 5 rows"), qPrintable(v_->infoLabel()->text()));
    shot(v_.get(), "viewer-type-table");
  }

  void aTypeShownAsTextOrByItsDescription() {
    QVERIFY(v_->show("n.note", Value::make<std::string>("test.note", "remember")));
    QCOMPARE(v_->page(), ViewerWidget::Page::Text);
    QCOMPARE(v_->findChild<QPlainTextEdit*>()->toPlainText(), QString("note: remember"));
    QVERIFY(v_->show("o.thing", Value::make<int>("test.opaque", 1)));
    QCOMPARE(v_->page(), ViewerWidget::Page::Message);
    QVERIFY(v_->title().contains("an opaque thing"));
  }

  void aTypeShownInTheScene() {
    Scene3D scene;
    const Value a = Value::make<Anchor>("test.anchor", Anchor{1, 2, 3});
    QCOMPARE(Scene3D::kindOf(a), LayerKind::Pose);
    QVERIFY2(!Scene3D::isSpatial(a), "a converted view: shown in 3D when asked for");
    QVERIFY(Scene3D::isSpatial(Value::make<Pose>(type::Pose, Pose::Identity())));
    QVERIFY(!Scene3D::canShow(Value::make<Grid>("test.grid", Grid{2})));
    QVERIFY(scene.setValue("a", a));
    const Layer* l = scene.layer("a");
    QVERIFY(l && !l->geometry.lines.empty());
    // The frame's axes start at the anchor.
    const ColorVertex& o = l->geometry.lines.front();
    QCOMPARE(Eigen::Vector3f(o.x, o.y, o.z), Eigen::Vector3f(1, 2, 3));
  }
};

INET_GUI_TEST_CLASS(ViewerTypesGui)
#include "TestViewerTypes.moc"
