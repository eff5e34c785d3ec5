// The Designer's autosave: written within the interval, offered and restored by the next start,
// removed by a save and a clean exit; locked by the window (and the process) that writes it, so a
// running Designer's work is never offered, and a dead one's stale lock hides nothing.

#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QMessageBox>
#include <QElapsedTimer>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <cstdlib>

#include "DesignerFixture.h"
#include "GuiTestMain.h"
#include "NetScene.h"
#include "NetView.h"
#include "logicnet/NetFile.h"

using namespace inet;
using namespace inet::designer;
using namespace inet::designer::test;

class DesignerAutosaveGui : public DesignerFixture {
  Q_OBJECT

  // The autosave folder is under the home folder (QStandardPaths' test mode): each test process
  // gets a home of its own, so that two autosave tests running at once do not remove each
  // other's files.
  QTemporaryDir home_;
  void ownHome() {
    QVERIFY(home_.isValid());
    qputenv("HOME", home_.path().toUtf8());
    QStandardPaths::setTestModeEnabled(true);
  }

  // w.offerRestore(), its dialog answered with a click on "Restore": the dialog's question;
  // `clicked` says whether it had the button. `shot`: a screenshot of it under
  // $INET_GUI_SCREENSHOT_DIR by that name.
  QString restoreThroughTheDialog(MainWindow& w, bool& clicked, const char* shot = nullptr) {
    QString asked;
    QTimer::singleShot(300, this, [&] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (!box) return;
      asked = box->text();
      if (const char* dir = std::getenv("INET_GUI_SCREENSHOT_DIR"); dir && shot) box->grab().save(QString(dir) + "/" + shot);
      for (QAbstractButton* b : box->buttons())
        if (b->text() == "Restore") {
          QTest::mouseClick(b, Qt::LeftButton);
          clicked = true;
        }
    });
    w.offerRestore();
    return asked;
  }

 private slots:
  // Autosave: a change is written to the autosave file within the interval; the next start can
  // restore it as unsaved changes of the original file; saving removes it, and so does a clean exit.
  void autosaveWrittenAndRestored() {
    ownHome();
    QDir(MainWindow::autosaveDirectory()).removeRecursively();
    QTemporaryDir dir;
    const QString file = writeFile(dir, "chain.inet", chainNet());
    QVERIFY(w_->openFile(file, true));
    QCOMPARE(w_->autosaveInterval(), 60);  // the default
    w_->setAutosaveInterval(1);
    const QString autosave = MainWindow::autosaveFileFor(file);
    QVERIFY(autosave.startsWith(MainWindow::autosaveDirectory()));
    QTest::qWait(1300);
    QVERIFY2(!QFile::exists(autosave), "nothing to autosave while the net is unchanged");
    const int thr = w_->net()->blockByName("threshold")->id();
    clickBlock(thr);
    typeInto(editor<QDoubleSpinBox>("param-value"), "55");
    const std::string changed = saveNetToString(*w_->net());
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(autosave), 5000);
    // Within an interval or two the file holds the net's exact text (a tick may have come while
    // the edit was on its way; the next one writes it again).
    auto autosaved = [&] {
      QFile a(autosave);
      return a.open(QIODevice::ReadOnly) ? a.readAll() : QByteArray();
    };
    QTRY_COMPARE_WITH_TIMEOUT(autosaved(), QByteArray::fromStdString(changed), 5000);

    // While this window runs, its autosave is not offered to another Designer: it holds a lock.
    QVERIFY(QFile::exists(autosave + ".lock"));
    QVERIFY(MainWindow::restoreCandidates().empty());
    // "The next start" after this window's process died: the lock is let go of (a dead
    // process's lock is stale), the file stays, and a second window finds it.
    w_->abandonAutosaves();
    auto next = std::make_unique<MainWindow>();
    std::vector<AutosaveCandidate> left = MainWindow::restoreCandidates();
    QCOMPARE(left.size(), std::size_t(1));
    QCOMPARE(left[0].autosaveFile, autosave);
    QCOMPARE(left[0].original, QFileInfo(file).absoluteFilePath());
    // At start the window offers it in a dialog; "Restore" takes it (restore(), as the API).
    next->show();
    QVERIFY(QTest::qWaitForWindowExposed(next.get()));
    bool clicked = false;
    const QString asked = restoreThroughTheDialog(*next, clicked, "designer-restore.png");
    QVERIFY2(clicked, "no dialog with a Restore button");
    qInfo("the dialog asked: %s", qPrintable(asked));
    QVERIFY(asked.contains(QFileInfo(file).absoluteFilePath()));
    QCOMPARE(saveNetToString(*next->net()), changed);
    QCOMPARE(next->fileName(), QFileInfo(file).absoluteFilePath());
    QVERIFY(next->windowTitle().contains('*'));
    QCOMPARE(formatParam(next->net()->blockByName("threshold")->paramValue("value")), std::string("55"));
    QVERIFY(QFile::exists(autosave + ".lock"));  // the window that restored it holds it now
    QVERIFY(MainWindow::restoreCandidates().empty());
    QVERIFY(next->saveFile(next->fileName()));
    QVERIFY(!QFile::exists(autosave));  // saved: the autosave is gone
    QVERIFY(!QFile::exists(autosave + ".lock"));
    QCOMPARE(loadNet(file.toStdString())->blockByName("threshold")->param<double>("value"), 55.0);
    next.reset();

    // A clean exit removes what the window autosaved.
    typeInto(editor<QDoubleSpinBox>("param-value"), "56");
    QCOMPARE(w_->autosaveNow(), 1);
    QVERIFY(QFile::exists(autosave));
    w_->close();
    QVERIFY(!QFile::exists(autosave));
    QVERIFY(!QFile::exists(autosave + ".lock"));
    QVERIFY(MainWindow::restoreCandidates().empty());
  }

  // Across processes: another process holding the lock of an autosave (a Designer that runs)
  // hides it from restoreCandidates(); once that process has died, its lock is stale and the
  // file is offered. The other process is a child that takes the lock and then waits, or
  // exits without letting go of it.
  void autosaveLockOfAnotherProcess() {
    ownHome();
    QDir(MainWindow::autosaveDirectory()).removeRecursively();
    QVERIFY(QDir().mkpath(MainWindow::autosaveDirectory()));
    const QString autosave = MainWindow::autosaveFileFor("/somewhere/net.inet");
    {
      QFile f(autosave), src(autosave + ".source");
      QVERIFY(f.open(QIODevice::WriteOnly) && src.open(QIODevice::WriteOnly));
      f.write(chainNet());
      src.write("/somewhere/net.inet");
    }
    QCOMPARE(MainWindow::restoreCandidates().size(), std::size_t(1));  // no lock: offered
    // Another process holds the lock (a Designer that is still running).
    QProcess holder;
    holder.start(INET_LOCK_HOLDER, {autosave + ".lock"});
    QVERIFY2(holder.waitForStarted(10000), "the lock holder did not start");
    QVERIFY2(holder.waitForReadyRead(10000), "the lock holder said nothing");
    QCOMPARE(holder.readLine().trimmed(), QByteArray("locked"));
    QVERIFY(QFile::exists(autosave + ".lock"));
    QVERIFY2(MainWindow::restoreCandidates().empty(), "the autosave of a running Designer was offered");
    holder.kill();  // SIGKILL: it leaves its lock file behind
    QVERIFY(holder.waitForFinished(10000));
    QVERIFY(QFile::exists(autosave + ".lock"));  // left behind, stale now
    std::vector<AutosaveCandidate> left = MainWindow::restoreCandidates();
    QCOMPARE(left.size(), std::size_t(1));
    QCOMPARE(left[0].original, QString("/somewhere/net.inet"));
    QDir(MainWindow::autosaveDirectory()).removeRecursively();
  }

  // A real Designer process killed (SIGKILL) after an edit it did not save: the next start offers
  // its autosave, which holds that edit. The edit is made in that process as the property editor
  // makes it (--set threshold.value=55: one undoable, unsaved edit); its nets run in its own
  // process or in an engine process, as the test's variant says.
  void aDesignerKilledAfterAnEditOffersItsLastEdit() {
    QTemporaryDir dir;
    const QString file = dir.filePath("table4.inet");
    QVERIFY(QFile::copy(QString(INET_SOURCE_DIR) + "/nets/gray-threshold.inet", file));
    const double before = loadNet(file.toStdString())->blockByName("threshold")->param<double>("value");
    QVERIFY(before != 55);
    const QString config = dir.filePath("config"), data = dir.filePath("data");
    {
      QSettings s(config + "/ImageNets/Designer.conf", QSettings::IniFormat);
      s.setValue("autosaveSeconds", 1);
      s.setValue("isolatedRuns", qEnvironmentVariableIntValue("INET_DESIGNER_ISOLATED") == 1);
    }
    QProcess designer;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CONFIG_HOME", config);
    env.insert("XDG_DATA_HOME", data);
    designer.setProcessEnvironment(env);
    designer.setProcessChannelMode(QProcess::ForwardedChannels);
    QElapsedTimer clock;
    clock.start();
    designer.start(INET_DESIGNER, {file, "--set", "threshold.value=55", "--run"});
    QVERIFY2(designer.waitForStarted(10000), "the Designer did not start");
    const QString autosaves = data + "/ImageNets/ImageNet Designer/autosave";
    auto autosavedValue = [&]() -> double {
      for (const QFileInfo& f : QDir(autosaves).entryInfoList({"*.inet"}, QDir::Files)) {
        try {
          return loadNet(f.absoluteFilePath().toStdString())->blockByName("threshold")->param<double>("value");
        } catch (const std::exception&) {
        }
      }
      return -1;
    };
    // Written within the interval (1 s here) of the edit.
    QTRY_COMPARE_WITH_TIMEOUT(autosavedValue(), 55.0, 30000);
    const qint64 savedAfter = clock.elapsed();
    QVERIFY2(designer.state() == QProcess::Running, "the Designer ended by itself");
    designer.kill();  // SIGKILL: no clean exit, its lock is left behind
    QVERIFY(designer.waitForFinished(10000));
    QCOMPARE(designer.exitStatus(), QProcess::CrashExit);
    QVERIFY(!QDir(autosaves).entryList({"*.lock"}, QDir::Files).isEmpty());
    qInfo("the killed Designer had autosaved its edit %lld ms after it started", static_cast<long long>(savedAfter));

    // The next start (a window of this process, looking where that Designer wrote) offers it.
    QStandardPaths::setTestModeEnabled(false);
    qputenv("XDG_DATA_HOME", data.toUtf8());
    const QString app = QCoreApplication::applicationName(), org = QCoreApplication::organizationName();
    QCoreApplication::setApplicationName("ImageNet Designer");  // (where the Designer keeps them)
    QCoreApplication::setOrganizationName("ImageNets");
    struct Back {
      QString app, org;
      ~Back() {
        QCoreApplication::setApplicationName(app);
        QCoreApplication::setOrganizationName(org);
        qunsetenv("XDG_DATA_HOME");
      }
    } back{app, org};
    std::vector<AutosaveCandidate> left = MainWindow::restoreCandidates();
    QCOMPARE(left.size(), std::size_t(1));
    QCOMPARE(left[0].original, QFileInfo(file).absoluteFilePath());
    auto next = std::make_unique<MainWindow>();
    next->setIsolatedRuns(false);
    next->show();
    QVERIFY(QTest::qWaitForWindowExposed(next.get()));
    bool clicked = false;
    restoreThroughTheDialog(*next, clicked);
    QVERIFY2(clicked, "no dialog with a Restore button");
    QCOMPARE(next->fileName(), QFileInfo(file).absoluteFilePath());
    QVERIFY(next->windowTitle().contains('*'));
    QCOMPARE(next->net()->blockByName("threshold")->param<double>("value"), 55.0);
    // The file on disk was never touched: the edit lives in the autosave only, until saved.
    QCOMPARE(loadNet(file.toStdString())->blockByName("threshold")->param<double>("value"), before);
    next->abandonAutosaves();
    next.reset();
  }

  // A net changed on disk by another program while it is open: the window notices and asks;
  // Reload takes the disk's net, Keep keeps the window's (then unsaved); its own saves ask
  // nothing, and a file removed is told in the log.
  void netChangedOnDiskIsNoticedAndAsked() {
    QTemporaryDir dir;
    const QString file = dir.filePath("net.inet");
    auto write = [&](const char* level) {
      auto n = loadNet(INET_SOURCE_DIR "/nets/gray-threshold.inet");
      n->setParamText("threshold.value", level);
      saveNet(*n, file.toStdString());
    };
    write("90");
    QVERIFY(w_->openFile(file, true));
    auto level = [&] { return w_->net()->blockByName("threshold")->param<double>("value"); };
    QCOMPARE(level(), 90.0);
    // Answers the next question with `button`; what it asked lands in `asked`.
    QString asked;
    auto answer = [&](const QString& button) {
      asked.clear();
      auto* poll = new QTimer(this);
      poll->setInterval(50);
      connect(poll, &QTimer::timeout, this, [this, poll, button, &asked] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box) return;
        asked = box->text() + " " + box->informativeText();
        if (const char* shot = std::getenv("INET_GUI_SCREENSHOT_DIR"))
          box->grab().save(QString(shot) + "/designer-changed-on-disk.png");
        for (QAbstractButton* b : box->buttons())
          if (b->text() == button) QTest::mouseClick(b, Qt::LeftButton);
        poll->deleteLater();
      });
      poll->start();
    };

    // The window's own save asks nothing.
    w_->setParam(w_->net()->blockByName("threshold")->id(), "value", "100");
    QVERIFY(w_->saveFile(file));
    QTest::qWait(1000);
    QVERIFY2(!QApplication::activeModalWidget(), "the window's own save was taken for another program's");

    // Another program writes the net: Reload takes it.
    answer("Reload");
    write("77");
    QTRY_VERIFY_WITH_TIMEOUT(asked.contains("was changed by another program"), 10000);
    QTRY_COMPARE_WITH_TIMEOUT(level(), 77.0, 5000);
    QVERIFY(!w_->isModified());
    qInfo("the window asked: %s", qPrintable(asked));

    // Again, with an edit made here: the question says what Reload loses; Keep keeps this net.
    w_->setParam(w_->net()->blockByName("threshold")->id(), "value", "60");
    answer("Keep this version");
    write("55");
    QTRY_VERIFY_WITH_TIMEOUT(asked.contains("are lost"), 10000);
    QTest::qWait(200);
    QCOMPARE(level(), 60.0);
    QVERIFY(w_->isModified());
    QVERIFY(w_->windowTitle().contains("*"));
    // The same bytes are not asked about twice.
    QTest::qWait(1000);
    QVERIFY(!QApplication::activeModalWidget());

    // Removed: told, the net stays.
    QVERIFY(QFile::remove(file));
    QTRY_VERIFY_WITH_TIMEOUT(w_->statusBar()->currentMessage().contains("was removed or renamed on disk"), 10000);
    QCOMPARE(level(), 60.0);
    QVERIFY(w_->saveFile(file));  // and Save writes it again
    QVERIFY(QFile::exists(file));
  }
};

INET_GUI_TEST_CLASS(DesignerAutosaveGui)
#include "TestDesignerAutosave.moc"
