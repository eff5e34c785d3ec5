#include "DemosMenu.h"

#include <QCoreApplication>
#include <QDir>

#include "logicnet/NetFile.h"

namespace inet::designer {

QString demoDirectory() {
  QDir exe(QCoreApplication::applicationDirPath());
  for (const QString& rel : {QString("../share/imagenets/nets"), QString("../../../nets"), QString("../../nets")})
    if (QDir d(exe.filePath(rel)); d.exists() && !d.entryList({"*.inet"}).isEmpty()) return d.canonicalPath();
#ifdef INET_SOURCE_DIR
  return QString(INET_SOURCE_DIR) + "/nets";
#else
  return {};
#endif
}

DemosMenu::DemosMenu(const QString& folder, QWidget* parent) : QMenu(tr("&Demos"), parent), folder_(folder) {
  for (const QFileInfo& fi : QDir(folder).entryInfoList({"*.inet"}, QDir::Files, QDir::Name)) {
    const QString path = fi.absoluteFilePath();
    QAction* a = addAction(fi.completeBaseName(), this, [this, path] { emit openRequested(path); });
    a->setData(path);
  }
  if (actions().isEmpty()) addAction(tr("(no demo nets in %1)").arg(folder))->setEnabled(false);
  setToolTipsVisible(true);
  connect(this, &QMenu::aboutToShow, this, &DemosMenu::describe);
}

void DemosMenu::describe() {
  if (described_) return;
  described_ = true;
  for (QAction* a : actions()) {
    const QString path = a->data().toString();
    if (path.isEmpty()) continue;
    try {
      const QString d = QString::fromStdString(loadNet(path.toStdString())->description());
      a->setToolTip(d);
      a->setStatusTip(d);
    } catch (const std::exception& e) {
      a->setToolTip(tr("This net does not load: %1").arg(QString::fromStdString(e.what())));
    }
  }
}

}  // namespace inet::designer
