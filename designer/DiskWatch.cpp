#include "DiskWatch.h"

#include <QFile>
#include <QFileInfo>

namespace inet::designer {

DiskWatch::DiskWatch(QObject* parent) : QObject(parent) {
  settle_.setSingleShot(true);
  settle_.setInterval(300);
  connect(&settle_, &QTimer::timeout, this, &DiskWatch::check);
  connect(&watcher_, &QFileSystemWatcher::fileChanged, this, [this](const QString& f) {
    if (f == file_) settle_.start();
  });
  // A file replaced by a rename (as every careful program saves, this one too) is no longer the
  // one watched: the folder tells of it.
  connect(&watcher_, &QFileSystemWatcher::directoryChanged, this, [this] {
    if (!file_.isEmpty()) settle_.start();
  });
}

QByteArray DiskWatch::read() const {
  QFile f(file_);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void DiskWatch::watch(const QString& file) {
  const QString f = file.isEmpty() ? QString() : QFileInfo(file).absoluteFilePath();
  if (f == file_) return;
  if (!watcher_.files().isEmpty()) watcher_.removePaths(watcher_.files());
  if (!watcher_.directories().isEmpty()) watcher_.removePaths(watcher_.directories());
  file_ = f;
  settle_.stop();
  if (file_.isEmpty()) return;
  watcher_.addPath(QFileInfo(file_).absolutePath());
  if (QFileInfo::exists(file_)) watcher_.addPath(file_);
  takeAsKnown();
}

void DiskWatch::takeAsKnown() {
  if (file_.isEmpty()) return;
  known_ = read();
  gone_ = !QFileInfo::exists(file_);
  if (!gone_ && !watcher_.files().contains(file_)) watcher_.addPath(file_);
}

void DiskWatch::check() {
  if (file_.isEmpty()) return;
  if (busy_ && busy_()) {
    settle_.start(500);  // asked once the run or the dialog is over
    return;
  }
  if (!QFileInfo::exists(file_)) {
    if (!gone_) {
      gone_ = true;
      emit removed(file_);
    }
    return;
  }
  if (!watcher_.files().contains(file_)) watcher_.addPath(file_);
  const QByteArray now = read();
  gone_ = false;
  if (now == known_) return;  // (its own save, or the same bytes written again)
  known_ = now;  // told once; the window takes it or keeps its own
  emit changed(file_);
}

}  // namespace inet::designer
