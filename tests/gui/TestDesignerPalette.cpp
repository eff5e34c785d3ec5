// Finding a block among all of them: the palette's search by name, by category, by words of the
// description and by port type, typed as a user types it, against the block registry itself.

#include <QLineEdit>
#include <QTest>
#include <QTreeWidget>

#include "DesignerFixture.h"
#include "GuiTestMain.h"
#include "PaletteWidget.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/PluginManager.h"

using namespace inet;
using namespace inet::designer;
using namespace inet::designer::test;

class DesignerPaletteGui : public DesignerFixture {
  Q_OBJECT

  /// What the palette shows after `text` is typed into its search line, sorted.
  QStringList shownFor(const QString& text) {
    QLineEdit* f = w_->palette()->filterEdit();
    QTest::mouseClick(f, Qt::LeftButton);
    QTest::keyClick(f, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClick(f, Qt::Key_Delete);
    QTest::keyClicks(f, text);
    settle();
    QStringList shown = w_->palette()->visibleTypes();
    shown.sort();
    return shown;
  }

  /// The registered types `keep` selects, sorted: what the palette should show.
  template <class Keep>
  static QStringList registered(Keep keep) {
    QStringList out;
    for (const BlockInfo* b : BlockRegistry::global().all())
      if (keep(*b)) out << QString::fromStdString(b->type);
    out.sort();
    return out;
  }

 private slots:
  void findsEveryBlockByNameCategoryAndPortType() {
    PluginManager::loadGlobalOnce().loadDeferred();
    w_->palette()->reload();
    const std::vector<const BlockInfo*> all = BlockRegistry::global().all();
    QVERIFY2(all.size() >= 200, qPrintable(QString::number(all.size())));
    QCOMPARE(shownFor("").size(), static_cast<qsizetype>(all.size()));
    // By its name, each block of the library: the best match is the block itself.
    int tried = 0;
    for (const BlockInfo* b : all) {
      const QString name = QString::fromStdString(b->name());
      if (name.size() < 4 || (tried++ % 7) != 0) continue;  // every seventh block, to keep the test short
      const QStringList shown = shownFor(QString::fromStdString(b->type));
      QVERIFY2(shown.contains(QString::fromStdString(b->type)), qPrintable(name));
      QCOMPARE(w_->palette()->bestMatch(), QString::fromStdString(b->type));
    }
    QVERIFY(tried > 20);
    // By name alone, as a user types it: lower case, part of the name.
    QCOMPARE(shownFor("kapur"), QStringList{"Measure/KapurEntropy"});
    QVERIFY(shownFor("foreach").contains("Net/ForEach"));
    QCOMPARE(w_->palette()->bestMatch(), QString("Net/ForEach"));
    // By category: every block of the category, and only blocks whose type or description
    // names it.
    const QStringList photo = registered([](const BlockInfo& b) { return b.category() == "Photo"; });
    QVERIFY(photo.size() >= 10);
    for (const QString& t : photo) QVERIFY2(shownFor("Photo/").contains(t), qPrintable(t));
    QCOMPARE(shownFor("Photo/"), photo);
    // By port type: exactly the blocks with such an input or output.
    auto withPort = [&](bool input, const std::string& type) {
      return registered([&](const BlockInfo& b) {
        for (const PortSpec& p : input ? b.documentedInputs() : b.outputs)
          if (p.type == type) return true;
        return false;
      });
    };
    for (const auto& [query, input, type] : {std::tuple{"in:image[]", true, "image[]"}, {"out:string[]", false, "string[]"},
                                             {"out:points2d", false, "points2d"}, {"in:camera", true, "camera"},
                                             {"out:pointcloud", false, "pointcloud"}}) {
      const QStringList want = withPort(input, type);
      QVERIFY2(!want.isEmpty(), query);
      QCOMPARE(shownFor(query), want);
    }
    QVERIFY(shownFor("in:image[]").contains("Photo/ExposureFusion"));
    QVERIFY(shownFor("out:string[]").contains("IO/ListFiles"));
    // Nothing matches nonsense; clearing the search shows everything again.
    QVERIFY(shownFor("no block is called this").isEmpty());
    QCOMPARE(shownFor("").size(), static_cast<qsizetype>(all.size()));
  }
};

INET_GUI_TEST_CLASS(DesignerPaletteGui)
#include "TestDesignerPalette.moc"
