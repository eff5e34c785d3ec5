#include "RunDisplay.h"

#include <QAction>
#include <QSignalBlocker>
#include <QStatusBar>
#include <opencv2/core.hpp>

#include "EventLogWidget.h"
#include "MainWindow.h"
#include "NetScene.h"
#include "PropertyWidget.h"
#include "ResultViews.h"
#include "RunController.h"

namespace inet::designer {

bool RunDisplay::checkBeforeRun() {
  if (window_.isAttached()) return true;  // the engine checks its net (the run's report says why not)
  const std::vector<Problem> problems = window_.net()->validate();
  if (problems.empty()) return true;
  // Nothing would run: say why now, on the blocks and in the log, instead of starting a run.
  NetScene* scene = window_.scene();
  scene->clearStatus();
  for (const Problem& p : problems) {
    logProblem(LogLevel::Warning, p, tr("Not run: "));
    if (p.blockId > 0) scene->setStatus(p.blockId, BlockStatus::Failed, 0);
  }
  window_.statusBar()->showMessage(problems.size() == 1
                                       ? tr("Not run: %1").arg(QString::fromStdString(problems.front().text))
                                       : tr("Not run: %1 problems, the first: %2 (see the event log)")
                                             .arg(problems.size())
                                             .arg(QString::fromStdString(problems.front().text)),
                                   15000);
  return false;
}

void RunDisplay::passStarting() {
  window_.scene()->clearStatus();
  window_.runAction()->setEnabled(false);
  window_.stopAction()->setEnabled(true);
  window_.statusBar()->showMessage(tr("Running..."));
}

void RunDisplay::continuousStarting() {
  endedHow_.clear();
  window_.scene()->clearStatus();
  window_.runAction()->setEnabled(false);
  window_.stopAction()->setEnabled(true);
  showContinuous(true);
  window_.statusBar()->showMessage(tr("Running continuously..."));
}

void RunDisplay::stopping() {
  if (window_.runner()->isContinuous()) endedHow_ = tr("stopped");
}

void RunDisplay::showContinuous(bool on) {
  QAction* a = window_.runContinuouslyAction();
  QSignalBlocker block(a);  // the action's toggled() would start or stop the run
  a->setChecked(on);
}

void RunDisplay::continuousEnded() {
  RunController* runner = window_.runner();
  showContinuous(false);
  if (!runner->isRunning()) {
    window_.runAction()->setEnabled(true);
    window_.stopAction()->setEnabled(false);
  }
  const RunResult& r = runner->lastResult();
  const int n = runner->passes();
  QString how = endedHow_;
  if (how.isEmpty()) {
    if (r.endOfStream && r.status == RunStatus::Done)
      how = tr("end of stream");
    else if (r.status == RunStatus::Failed && !r.failures.empty()) {
      const int failed = r.failures.front().blockId;
      const Block* b = window_.net()->block(failed);
      how = tr("failed in '%1'").arg(b ? QString::fromStdString(b->name()) : QString::number(failed));
    } else
      how = toString(r.status);
  }
  endedHow_.clear();
  window_.statusBar()->showMessage(tr("Continuous run: %1 after %2 (%3 passes/s)")
                                       .arg(how, n == 1 ? tr("1 pass") : tr("%1 passes").arg(n))
                                       .arg(runner->passesPerSecond(), 0, 'f', 1));
}

void RunDisplay::passFinished() {
  RunController* runner = window_.runner();
  NetScene* scene = window_.scene();
  Net& net = *window_.net();
  const bool continuous = runner->isContinuous();
  window_.runAction()->setEnabled(!continuous);
  window_.stopAction()->setEnabled(continuous);
  const RunResult& r = runner->lastResult();
  for (const Problem& p : r.problems) logProblem(LogLevel::Error, p);
  for (const auto& f : r.feedback) {
    QString line = QString("feedback %1: %2 after %3 iterations (%4)")
                       .arg(QString::fromStdString(f.blockName), toString(f.outcome))
                       .arg(f.iterations)
                       .arg(QString::fromStdString(f.message));
    appendLog(static_cast<int>(LogLevel::Info), f.block, QString::fromStdString(f.blockName), line);
  }
  if (r.status == RunStatus::Invalid) {
    for (const Problem& p : r.problems)
      if (p.blockId > 0) scene->setStatus(p.blockId, BlockStatus::Failed, 0);
  } else if (runner->executor()) {
    for (int id : net.blockIds())
      scene->setStatus(id, runner->executor()->status(id), runner->executor()->duration(id).count());
  }
  if (continuous)
    window_.statusBar()->showMessage(tr("Running continuously: %1 passes, %2 passes/s, last pass %3 ms")
                                         .arg(runner->passes())
                                         .arg(runner->passesPerSecond(), 0, 'f', 1)
                                         .arg(static_cast<double>(r.duration.count()) / 1e6, 0, 'f', 1));
  else
    window_.statusBar()->showMessage(tr("Run %1: %2 blocks ran in %3 ms")
                                         .arg(toString(r.status))
                                         .arg(r.blocksRun)
                                         .arg(static_cast<double>(r.duration.count()) / 1e6, 0, 'f', 1),
                                     10000);
  if (!viewerBlock_) {
    // Nothing chosen yet: show the last block whose first output is an image, the net's result.
    const std::vector<int> ids = net.blockIds();
    for (auto it = ids.rbegin(); it != ids.rend(); ++it) {
      Block* b = net.block(*it);
      if (!b->outputs().empty() && std::string(b->outputValues()[0].type()) == type::Image) {
        window_.showPort(b->id(), QString::fromStdString(b->outputs()[0].name));
        break;
      }
    }
  }
  window_.results()->refresh();  // every viewer and 3D layer shows the new value of its port
  updateThumbnails();
  // Feedback loops leave their parameters at the chosen values: show them.
  if (!r.feedback.empty()) {
    std::vector<int> ids = scene->selectedBlocks();
    window_.properties()->setNet(&net);
    window_.properties()->setBlock(ids.size() == 1 ? net.block(ids.front()) : nullptr);
  }
  emit passShown();
}

void RunDisplay::updateThumbnails() {
  NetScene* scene = window_.scene();
  if (!scene->thumbnails()) return;
  const Net& net = *window_.net();
  for (int id : net.blockIds()) {
    const Block* b = net.block(id);
    cv::Mat m;
    if (!b->outputs().empty()) {
      const Value& v = b->outputValues()[0];
      if (!v.empty() && std::string(v.type()) == type::Image) m = v.get<cv::Mat>();
    }
    scene->setThumbnail(id, m.empty() ? QImage() : makeThumbnail(m));
  }
}

void RunDisplay::appendLog(int level, int blockId, const QString& block, const QString& text) {
  window_.eventLog()->append(level, blockId, block, text);
}

void RunDisplay::logProblem(LogLevel level, const Problem& p, const QString& prefix) {
  const Block* b = p.blockId > 0 ? window_.net()->block(p.blockId) : nullptr;
  appendLog(static_cast<int>(level), p.blockId, b ? QString::fromStdString(b->name()) : QString(),
            prefix + QString::fromStdString(p.text));
}

}  // namespace inet::designer
