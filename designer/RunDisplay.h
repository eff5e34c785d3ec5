#pragma once
// What the Designer shows of runs: the states of the Run actions, the status line when a pass
// or a continuous run starts and ends, the blocks' badges and thumbnails, the first viewer's
// port when nothing was chosen, and the event log rows of problems and feedback loops.

#include <QObject>
#include <QString>

#include "logicnet/Events.h"
#include "logicnet/Net.h"

namespace inet::designer {

class MainWindow;

/// The run display of a window; the window starts and stops the runs.
class RunDisplay : public QObject {
  Q_OBJECT
 public:
  explicit RunDisplay(MainWindow& window) : window_(window) {}

  /// Validates the net before a run; with problems, says them (log, badges, status bar) and
  /// returns false: the run does not start.
  bool checkBeforeRun();
  /// A single pass starts.
  void passStarting();
  /// A continuous run starts.
  void continuousStarting();
  /// The user stops the run (a continuous run then ends "stopped").
  void stopping();
  /// Checks or unchecks Run continuously without running or stopping anything.
  void showContinuous(bool on);
  /// A pass ended: its problems and feedback loops in the log, the badges, the status line,
  /// the viewers, the thumbnails; then passShown().
  void passFinished();
  /// A continuous run ended: how and after how many passes, in the status bar.
  void continuousEnded();
  /// Makes the blocks' thumbnails from their outputs (when thumbnails are on).
  void updateThumbnails();
  /// The block the first viewer shows (0: none chosen yet; a run then shows the net's result).
  void setViewerBlock(int blockId) { viewerBlock_ = blockId; }
  void appendLog(int level, int blockId, const QString& block, const QString& text);
  /// A problem of the net in the event log, with the name of its block.
  void logProblem(LogLevel level, const Problem& p, const QString& prefix = {});

 signals:
  /// A pass ended and everything it changed is shown.
  void passShown();

 private:
  MainWindow& window_;
  int viewerBlock_ = 0;
  QString endedHow_;  // why the continuous run ended, for the status bar
};

}  // namespace inet::designer
