#pragma once
// The canvas: a QGraphicsScene that mirrors a Net. It never edits the net itself; it asks the
// window to (requestLink, requestMove), which records each edit for undo.

#include <QGraphicsItem>
#include <QGraphicsScene>
#include <map>
#include <set>
#include <QImage>
#include <map>

#include "logicnet/Events.h"
#include "logicnet/Net.h"

namespace cv {
class Mat;
}

namespace inet::designer {

class BlockItem;

/// The largest size of a block's thumbnail, in pixels (the aspect ratio is kept).
constexpr int kThumbnailWidth = 96, kThumbnailHeight = 72;
/// A block's thumbnail of image `m`: shrunk with cv::resize (INTER_AREA) to fit in
/// kThumbnailWidth x kThumbnailHeight (never enlarged), then converted as the viewer converts
/// images (toQImage). Null for an empty image.
QImage makeThumbnail(const cv::Mat& m);

/// The radius of a port's circle, in scene units (a missing link's ring is 1.5 further out).
constexpr double kPortRadius = 5.5;

/// One port of a block on the canvas.
class PortItem : public QGraphicsItem {
 public:
  PortItem(BlockItem* block, bool input, int index, const PortSpec& spec);
  QRectF boundingRect() const override;
  void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override;
  bool isInput() const { return input_; }
  const std::string& name() const { return name_; }
  const std::string& typeId() const { return type_; }
  BlockItem* block() const { return block_; }
  QPointF anchor() const { return scenePos(); }
  void setHighlight(int h) {
    highlight_ = h;
    update();
  }
  /// While a link is dragged: 1 this input can take it, -1 it cannot, 0 no drag.
  int highlight() const { return highlight_; }
  /// A required input without a link: drawn with a warning ring (the block cannot run).
  void setMissing(bool missing);
  bool isMissing() const { return missing_; }
  bool isOptional() const { return optional_; }

 protected:
  void mousePressEvent(QGraphicsSceneMouseEvent* e) override;

 private:
  BlockItem* block_;
  bool input_;
  int index_;
  std::string name_, type_;
  QString tip_;
  bool optional_ = false, missing_ = false;
  int highlight_ = 0;  // 1 compatible, -1 not
};

/// A block: header with its name in the category's colour, typed ports, a status badge.
class BlockItem : public QGraphicsItem {
 public:
  BlockItem(const Block& block, bool hasFeedback);
  QRectF boundingRect() const override;
  void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override;
  int blockId() const { return id_; }
  void setStatus(BlockStatus s, qint64 ns);
  BlockStatus status() const { return status_; }
  /// A word on the block in red in place of its time ("crashed: SIGSEGV"), with `tip` on hover;
  /// empty: none. A run of the block clears it.
  void setNote(const QString& note, const QString& tip);
  const QString& note() const { return note_; }
  /// The centre of the status badge, in item coordinates.
  QPointF badgeCentre() const;
  PortItem* port(bool input, const std::string& name) const;
  const std::vector<PortItem*>& ports() const { return ports_; }
  /// The picture under the ports (null: none); the block grows to make room for it.
  void setThumbnail(const QImage& image);
  const QImage& thumbnail() const { return thumbnail_; }
  /// Where the thumbnail is drawn, in item coordinates (empty without one).
  QRectF thumbnailRect() const;

 protected:
  QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;
  void mouseReleaseEvent(QGraphicsSceneMouseEvent* e) override;
  void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* e) override;
  void contextMenuEvent(QGraphicsSceneContextMenuEvent* e) override;

 private:
  int id_;
  QString name_, type_;
  QColor colour_;
  bool designerOnly_;
  double width_ = 190, height_ = 60;
  double bodyHeight_ = 60;  // without the thumbnail
  QImage thumbnail_;
  std::vector<PortItem*> ports_;
  BlockStatus status_ = BlockStatus::Idle;
  qint64 ns_ = 0;
  QString note_;
};

class NetScene : public QGraphicsScene {
  Q_OBJECT
 public:
  explicit NetScene(QObject* parent = nullptr);
  ~NetScene() override;
  /// Shows `net` (rebuilding every item); nullptr clears. The scene observes the net
  /// (Net::observe) from then on.
  void setNet(const Net* net);
  /// After an edit: updates the items the net's changes concern (a parameter: its block's item
  /// only; a link: its curve and the rings of its input; a block: its item and its links), keeping
  /// the selection. A net replaced as a whole (an undo) is drawn again.
  void sync();
  /// Block items made since the scene was created, and the blocks whose items the last sync()
  /// made, changed or removed (for tests and benchmarks).
  std::size_t itemsBuilt() const { return built_; }
  const std::set<int>& touchedBySync() const { return touched_; }
  /// Selects exactly the blocks `ids`.
  void selectBlocks(const std::vector<int>& ids);
  BlockItem* blockItem(int id) const;
  std::vector<int> selectedBlocks() const;
  /// The links selected (a click on a link selects it; Delete removes it).
  std::vector<Link> selectedLinks() const;
  /// The item drawn for the link into input `toPort` of block `toBlock` (nullptr: none).
  QGraphicsPathItem* linkItem(int toBlock, const std::string& toPort) const;
  void setStatus(int id, BlockStatus s, qint64 ns);
  /// See BlockItem::setNote(); kept when the items are rebuilt, until the block runs again.
  void setNote(int id, const QString& note, const QString& tip);
  void clearStatus();
  /// Thumbnails on blocks: off removes them (the blocks get their size back).
  void setThumbnails(bool on);
  bool thumbnails() const { return thumbnails_; }
  /// Gives block `id` the thumbnail `image` (null: none). Ignored while thumbnails are off.
  /// Kept when the items are rebuilt after an edit.
  void setThumbnail(int id, const QImage& image);
  /// Starts dragging a new link from `port`.
  void beginLink(PortItem* port);
  /// The colour of a data type's ports and links.
  static QColor typeColour(const std::string& typeId);
  /// The ring around a required input without a link.
  static QColor missingColour() { return QColor(255, 159, 26); }

 signals:
  void requestLink(Link link);
  void linkRefused(QString why);
  /// A link drag from output `port` of `blockId` (of data type `typeId`) ended on empty canvas.
  void linkDroppedOnCanvas(int blockId, QString port, QString typeId, QPointF scenePos);
  void requestMove(std::vector<std::pair<int, QPointF>> moves);
  void portClicked(int blockId, QString port);
  void blockMoved();
  /// A block was double-clicked (a Net/SubNet block is entered then).
  void blockDoubleClicked(int blockId);
  /// The context menu was asked for on a block (it is selected by then).
  void blockContextMenu(int blockId, QPoint screenPos);

 protected:
  void mouseMoveEvent(QGraphicsSceneMouseEvent* e) override;
  void mouseReleaseEvent(QGraphicsSceneMouseEvent* e) override;

 private:
  friend class BlockItem;
  void rebuild();
  BlockItem* addBlockItem(int id);
  void removeBlockItem(int id);
  void addLinkItem(const Link& l);
  void drawLinksOf(int id);  // the curves of the links to and from block `id`
  void markMissing(int id);  // the rings of its inputs without a link
  void endLink(QPointF at);
  const Net* net_ = nullptr;
  int observer_ = 0;
  std::vector<NetChange> changes_;  // reported by the net since the last sync()
  std::size_t built_ = 0;
  std::set<int> touched_;
  std::map<int, BlockItem*> blocks_;
  std::map<std::pair<int, std::string>, QGraphicsPathItem*> links_;  // by (toBlock, toPort)
  bool thumbnails_ = false;
  std::map<int, QImage> thumbs_;  // by block id, while thumbnails are on
  std::map<int, std::pair<QString, QString>> notes_;  // by block id: note and tip
  PortItem* dragFrom_ = nullptr;
  QGraphicsPathItem* dragLine_ = nullptr;
};

}  // namespace inet::designer
