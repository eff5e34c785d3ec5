#include "Autosave.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <algorithm>

#include "MainWindow.h"
#include "logicnet/NetFile.h"

namespace inet::designer {

Autosave::Autosave(MainWindow& window) : window_(window) {
  QSettings settings("ImageNets", "Designer");
  setInterval(settings.value("autosaveSeconds", 60).toInt());
  connect(&timer_, &QTimer::timeout, this, [this] { now(); });
}

void Autosave::setInterval(int seconds) {
  seconds_ = std::max(0, seconds);
  if (seconds_ > 0)
    timer_.start(seconds_ * 1000);
  else
    timer_.stop();
}

QString Autosave::directory() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/autosave";
}

QString Autosave::fileFor(const QString& path) {
  QString key = path.isEmpty()
                    ? QString("untitled")
                    : QString::fromLatin1(QCryptographicHash::hash(QFileInfo(path).absoluteFilePath().toUtf8(),
                                                                   QCryptographicHash::Sha1)
                                              .toHex()
                                              .left(16));
  return directory() + "/" + key + ".inet";
}

int Autosave::now() {
  const std::vector<std::pair<const Net*, QString>> todo = window_.unsavedLevels();
  if (todo.empty()) return 0;
  if (!QDir().mkpath(directory())) return 0;
  int written = 0;
  for (auto& [net, file] : todo) {
    const QString target = fileFor(file);
    QSaveFile out(target), source(target + ".source");
    if (!out.open(QIODevice::WriteOnly) || !source.open(QIODevice::WriteOnly)) continue;
    out.write(QByteArray::fromStdString(saveNetToString(*net)));
    source.write(file.toUtf8());
    if (source.commit() && out.commit()) {
      if (!written_.count(target)) written_[target] = lock(target);
      ++written;
    }
  }
  if (written) window_.statusBar()->showMessage(tr("Autosaved"), 2000);
  return written;
}

void Autosave::remove(const QString& path) {
  const QString f = fileFor(path);
  QFile::remove(f);
  QFile::remove(f + ".source");
  written_.erase(f);
}

void Autosave::removeAll() {
  for (const auto& [f, lock] : written_) {
    QFile::remove(f);
    QFile::remove(f + ".source");
  }
  written_.clear();  // and the locks
}

std::unique_ptr<QLockFile> Autosave::lock(const QString& autosaveFile) {
  auto lock = std::make_unique<QLockFile>(autosaveFile + ".lock");
  lock->setStaleLockTime(0);  // stale only when its process is gone, however old
  if (!lock->tryLock(0)) return nullptr;
  return lock;
}

std::vector<AutosaveCandidate> Autosave::candidates() {
  std::vector<AutosaveCandidate> out;
  QDir d(directory());
  for (const QFileInfo& fi : d.entryInfoList({"*.inet"}, QDir::Files, QDir::Time)) {
    {
      // A Designer that is running holds the lock; one that died left a stale lock, which
      // tryLock() takes over (and the lock object lets go of at once).
      QLockFile probe(fi.absoluteFilePath() + ".lock");
      probe.setStaleLockTime(0);
      if (!probe.tryLock(0)) continue;
    }
    AutosaveCandidate c;
    c.autosaveFile = fi.absoluteFilePath();
    c.written = fi.lastModified();
    QFile source(c.autosaveFile + ".source");
    if (source.open(QIODevice::ReadOnly)) c.original = QString::fromUtf8(source.readAll());
    out.push_back(c);
  }
  return out;
}

bool Autosave::restore(const AutosaveCandidate& c) {
  QFile in(c.autosaveFile);
  if (!in.open(QIODevice::ReadOnly)) return false;
  const std::string text = in.readAll().toStdString();
  const QString base = c.original.isEmpty() ? QString() : QFileInfo(c.original).absolutePath();
  std::unique_ptr<Net> n;
  try {
    n = loadNetFromString(text, c.autosaveFile.toStdString(), base.toStdString());
  } catch (const std::exception& e) {
    window_.statusBar()->showMessage(tr("Cannot restore: ") + QString::fromStdString(e.what()), 10000);
    return false;
  }
  window_.showRestored(std::move(n), c.original);
  if (!written_.count(c.autosaveFile)) written_[c.autosaveFile] = lock(c.autosaveFile);
  window_.statusBar()->showMessage(
      tr("Restored the unsaved work of %1 (autosaved %2)")
          .arg(c.original.isEmpty() ? tr("an untitled net") : c.original, c.written.toString("yyyy-MM-dd hh:mm:ss")),
      10000);
  return true;
}

void Autosave::offerRestore() {
  std::vector<AutosaveCandidate> all = candidates();
  if (all.empty()) return;
  const AutosaveCandidate& c = all.front();
  QMessageBox box(
      QMessageBox::Question, tr("Restore unsaved work"),
      tr("The Designer did not close cleanly. Restore the unsaved changes of %1, autosaved %2?")
          .arg(c.original.isEmpty() ? tr("an untitled net") : c.original, c.written.toString("yyyy-MM-dd hh:mm:ss")),
      QMessageBox::NoButton, &window_);
  QPushButton* yes = box.addButton(tr("Restore"), QMessageBox::AcceptRole);
  QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
  box.addButton(tr("Not now"), QMessageBox::RejectRole);
  if (all.size() > 1)
    box.setInformativeText(tr("%n more autosaved net(s) are kept for the next start; Discard removes them all.",
                              nullptr, static_cast<int>(all.size() - 1)));
  box.exec();
  if (box.clickedButton() == yes) {
    restore(c);
  } else if (box.clickedButton() == discard) {
    for (const AutosaveCandidate& a : all) {
      QFile::remove(a.autosaveFile);
      QFile::remove(a.autosaveFile + ".source");
    }
  }
}

}  // namespace inet::designer
