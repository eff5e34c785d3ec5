#pragma once
// Autosave: the unsaved changes of every open level are written to the autosave folder now and
// then, so that a Designer that crashes or is killed loses little; the next start offers them.

#include <QCoreApplication>
#include <QDateTime>
#include <QLockFile>
#include <QObject>
#include <QString>
#include <QTimer>
#include <map>
#include <memory>
#include <vector>

namespace inet::designer {

class MainWindow;

/// An autosave file left behind (by a Designer that did not close cleanly).
struct AutosaveCandidate {
  QString autosaveFile;  ///< the file in the autosave folder
  QString original;      ///< the net it is a copy of ("" for a net never saved)
  QDateTime written;
};

/// The autosave of a window: a timer, the files it wrote and its lock on each.
class Autosave : public QObject {
  Q_OBJECT
 public:
  /// Starts with the interval of the setting "autosaveSeconds" (default 60).
  explicit Autosave(MainWindow& window);

  /// Seconds between autosaves; 0 turns it off.
  void setInterval(int seconds);
  int interval() const { return seconds_; }
  /// Writes every level of the window with unsaved changes to its autosave file now; returns
  /// how many.
  int now();
  /// The folder of the autosave files (AppDataLocation/autosave).
  static QString directory();
  /// The autosave file of the net saved as `path` ("" for a net never saved).
  static QString fileFor(const QString& path);
  /// The autosave files left in the folder by Designers that did not close cleanly, newest
  /// first. A window holds a lock on every autosave file it writes (a QLockFile beside it, with
  /// its process id), so the files of a Designer that is still running are not offered; the
  /// lock of a process that died is stale and does not count.
  static std::vector<AutosaveCandidate> candidates();
  /// Removes the autosave file of the net saved as `path` (saved, or its changes given up).
  void remove(const QString& path);
  /// A clean exit: removes every autosave file this window wrote and lets go of the locks.
  void removeAll();
  /// Lets go of the locks on the autosave files and forgets them, leaving the files as a
  /// process that dies leaves them (for tests of the restore).
  void abandon() { written_.clear(); }
  /// Opens the autosaved net of `c` in the window as unsaved changes to its original file;
  /// false when it cannot be loaded.
  bool restore(const AutosaveCandidate& c);
  /// When autosave files are left, asks whether to restore the newest one (the others are kept
  /// for a later start); "Discard" removes them all.
  void offerRestore();

 private:
  /// A lock on `autosaveFile` (null when another running Designer holds it).
  static std::unique_ptr<QLockFile> lock(const QString& autosaveFile);

  MainWindow& window_;
  QTimer timer_;
  int seconds_ = 60;
  std::map<QString, std::unique_ptr<QLockFile>> written_;  // autosave files written, and the lock on each
};

}  // namespace inet::designer
