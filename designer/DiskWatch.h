#pragma once
// The file of the net shown, watched for changes made by other programs (another Designer, an
// editor, a checkout): the window hears when its bytes differ from the ones it has, or when the
// file is gone, and asks the user what to do.

#include <QByteArray>
#include <QFileSystemWatcher>
#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>

namespace inet::designer {

class DiskWatch : public QObject {
  Q_OBJECT
 public:
  explicit DiskWatch(QObject* parent = nullptr);

  /// Watches `file` ("": none). A new file's bytes now are taken as the ones the window has.
  void watch(const QString& file);
  const QString& file() const { return file_; }
  /// The file's bytes now are the window's (it was just saved or loaded, or the user keeps the
  /// window's net over a change): no question about them.
  void takeAsKnown();
  /// While `busy` says so (a run, a dialog), a change waits to be told.
  void setBusy(std::function<bool()> busy) { busy_ = std::move(busy); }

 signals:
  /// The file's bytes differ from the window's (told once for each new content).
  void changed(const QString& file);
  /// The file is gone (removed, or renamed away); told once until it is back.
  void removed(const QString& file);

 private:
  void check();
  QByteArray read() const;

  QFileSystemWatcher watcher_;
  QTimer settle_;  // changes come in bursts (a write, then a rename): looked at once they settle
  QString file_;
  QByteArray known_;
  bool gone_ = false;
  std::function<bool()> busy_;
};

}  // namespace inet::designer
