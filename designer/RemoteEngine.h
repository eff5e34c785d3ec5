#pragma once
// The Designer's side of an engine that runs elsewhere (File > Attach to engine): the client
// of its service, the watch stream whose news reach the GUI thread, the edits of the local copy
// of the net sent to it in order, and the connection, which is retried when lost.

#include <QObject>
#include <QString>
#include <QTimer>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "logicnet/Net.h"
#include "logicnet/RemoteClient.h"

namespace inet::designer {

class RemoteEngine : public QObject {
  Q_OBJECT
 public:
  /// Connects to the engine at `address`; throws remote::RemoteError when it does not answer
  /// or refuses the token. `net()` is then the engine's net as it was.
  /// `isolated`: see isIsolated(); `sharedMemoryFd`: the engine process's shared memory (-1: none).
  RemoteEngine(const QString& address, const QString& token, bool isolated = false, int sharedMemoryFd = -1,
               QObject* parent = nullptr);
  ~RemoteEngine() override;

  QString address() const { return address_; }
  /// "robot1 (pid 4242)"
  QString host() const { return host_; }
  bool isConnected() const { return connected_; }
  /// The engine's net when the connection was made (its text, blocks, whether it runs).
  const remote::RemoteNet& net() const { return net_; }

  /// The local copy of the engine's net: its edits go to the engine (parameters as they are
  /// made, other changes as the whole net a moment later), and the engine's values are put in
  /// its blocks' outputs. nullptr: none (detached).
  void setNet(Net* net);
  /// Isolated: the engine is this Designer's own (an engine process): the local net is the one
  /// that counts. setNet() sends it whole at once, with fileName (where it is saved: its folder
  /// resolves relative paths); every value of every pass comes back; a lost connection is not
  /// retried (the engine's owner starts another).
  bool isIsolated() const { return isolated_; }
  /// Where the local net is saved (isolated: sent with every whole net).
  void setFileName(const QString& fileName) { fileName_ = fileName; }

  /// The outputs ("block.port") whose values the engine sends after each pass.
  void setWatchedPorts(std::vector<std::string> ports);
  const std::vector<std::string>& watchedPorts() const { return ports_; }

  /// Asks the engine for the values inside its Net/SubNet block `block` (as its last pass left
  /// them) and puts them in the blocks of `into`, that block's net shown one level deeper, when
  /// they come (if it is still the local net then): subNetValuesArrived().
  void showSubNetValues(const std::string& block, const Net* into);

  void run();
  void startContinuous(int minPeriodMs);
  void stop();

 signals:
  void passReport(const inet::remote::RemotePass& report);
  /// A block of the pass going on began (BlockStatus::Running) or ended (its status and time).
  void blockProgress(int blockId, int status, qint64 nanoseconds);
  /// A value arrived and is in the local net's block now.
  void valueArrived(int blockId, const inet::Value& value);
  /// The history of the feedback loop on a block arrived (a watched "block.history").
  void historyArrived(int blockId, const inet::Value& history);
  void eventArrived(const inet::Event& e);
  /// showSubNetValues() put `count` values in the local net.
  void subNetValuesArrived(int count);
  /// The connection was lost (with why) or made again.
  void connectionChanged(bool connected, const QString& why);
  /// The engine refused a command or an edit (its message).
  void refused(const QString& what, const QString& why);

 private:
  /// Queues a call for the worker; parameter edits not sent yet go first.
  void post(std::function<void()> call, QString what);
  /// Sends the parameter edits held back (the run that follows in the same turn of the event
  /// loop takes them with it: one call instead of two), now.
  void flushSets();
  /// Sends the whole-net edit the timer still holds back, now.
  void flushEdits();
  void openWatch();
  void netChanged(const NetChange& c);
  void lost(const QString& why);
  void retry();
  /// Sends the local net whole; `allDirty`: every block computed again (another net).
  void sendNet(const QString& what, bool allDirty = false);
  /// Puts the parameters the engine's run changed into the local net (not sent back).
  void applyParams(const std::vector<remote::RemotePass::ParamChange>& changes);

  QString address_, host_;
  std::unique_ptr<remote::Client> client_;
  remote::RemoteNet net_;
  std::unique_ptr<remote::Watch> watch_;
  std::vector<std::string> ports_;
  Net* local_ = nullptr;
  int observer_ = 0;
  bool connected_ = true;
  bool editedWhileLost_ = false;
  bool retrying_ = false;
  bool isolated_ = false;
  bool applying_ = false;  // applyParams() is changing the local net
  QString fileName_;
  QTimer replaceTimer_, retryTimer_, setsTimer_;
  std::vector<std::pair<std::string, std::string>> pendingSets_;  // "block.param", text
  std::uint64_t generation_ = 0;  // of the watch stream: news of an old stream are dropped

  // The calls, in order, on a thread of their own: the GUI never waits for the network.
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::pair<std::function<void()>, QString>> calls_;
  bool quit_ = false;
  std::thread worker_;
};

}  // namespace inet::designer
