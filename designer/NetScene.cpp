#include "NetScene.h"

#include <QGraphicsSceneContextMenuEvent>

#include <QGraphicsPathItem>
#include <QGraphicsSceneMouseEvent>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "ViewerWidget.h"
#include "logicnet/Types.h"

namespace inet::designer {

namespace {
constexpr double kHeader = 22;
/// Below this zoom (scene units per pixel above 2.5) text is unreadable: blocks are drawn as
/// their boxes and status badge only, ports not at all (a redraw of 500 blocks stays in a frame).
constexpr double kDetailZoom = 0.4;
constexpr double kRow = 18;

QColor categoryColour(const std::string& category) {
  // A stable hue per top-level category, muted so that names stay readable.
  std::string top = category.substr(0, category.find('/'));
  unsigned h = 2166136261u;
  for (char c : top) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
  return QColor::fromHsv(static_cast<int>(h % 360), 110, 170);
}

QColor statusColour(BlockStatus s) {
  switch (s) {
    case BlockStatus::Running: return QColor("#f9a825");
    case BlockStatus::Done: return QColor("#43a047");
    case BlockStatus::Cached: return QColor("#81c784");
    case BlockStatus::Failed: return QColor("#e53935");
    case BlockStatus::Skipped: return QColor("#fb8c00");
    case BlockStatus::Cancelled: return QColor("#8d6e63");
    case BlockStatus::Off: return QColor("#424242");
    default: return QColor("#9e9e9e");
  }
}
}  // namespace

QColor NetScene::typeColour(const std::string& typeId) {
  auto t = TypeRegistry::instance().find(typeId);
  return QColor(QString::fromStdString(t ? t->color : std::string("#616161")));
}

QImage makeThumbnail(const cv::Mat& m) {
  if (m.empty() || m.dims != 2 || m.cols <= 0 || m.rows <= 0) return {};
  const double scale = std::min({1.0, static_cast<double>(kThumbnailWidth) / m.cols, static_cast<double>(kThumbnailHeight) / m.rows});
  const cv::Size size(std::max(1, static_cast<int>(std::lround(m.cols * scale))), std::max(1, static_cast<int>(std::lround(m.rows * scale))));
  cv::Mat small;
  if (size == m.size())
    small = m;
  else
    cv::resize(m, small, size, 0, 0, cv::INTER_AREA);
  return toQImage(small);
}

// ---- PortItem ------------------------------------------------------------------------------

PortItem::PortItem(BlockItem* block, bool input, int index, const PortSpec& spec)
    : QGraphicsItem(block),
      block_(block),
      input_(input),
      index_(index),
      name_(spec.name),
      type_(spec.type),
      tip_(QString::fromStdString(spec.name + " (" + spec.type + (input && spec.optional ? ", optional" : "") + ")\n" + spec.doc)),
      optional_(input && spec.optional) {
  setAcceptHoverEvents(true);
  setToolTip(tip_);
  setCursor(Qt::CrossCursor);
}

void PortItem::setMissing(bool missing) {
  if (missing == missing_) return;
  missing_ = missing;
  setToolTip(missing ? tip_ + QObject::tr("\n\nNot linked: the block cannot run until an output is linked here.") : tip_);
  update();
}

QRectF PortItem::boundingRect() const { return {-kPortRadius - 3, -kPortRadius - 3, 2 * kPortRadius + 6, 2 * kPortRadius + 6}; }

void PortItem::paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) {
  if (QStyleOptionGraphicsItem::levelOfDetailFromTransform(p->worldTransform()) < kDetailZoom) return;
  p->setRenderHint(QPainter::Antialiasing);
  QColor c = NetScene::typeColour(type_);
  QPen pen(highlight_ > 0 ? QColor("#ffffff") : QColor("#202020"), highlight_ > 0 ? 2.5 : 1);
  p->setPen(pen);
  p->setBrush(highlight_ < 0 ? c.darker(300) : c);
  p->drawEllipse(QPointF(0, 0), kPortRadius, kPortRadius);
  if (missing_ && highlight_ == 0) {
    p->setPen(QPen(NetScene::missingColour(), 2));
    p->setBrush(Qt::NoBrush);
    p->drawEllipse(QPointF(0, 0), kPortRadius + 1.5, kPortRadius + 1.5);
  }
}

void PortItem::mousePressEvent(QGraphicsSceneMouseEvent* e) {
  auto* s = static_cast<NetScene*>(scene());
  if (e->button() != Qt::LeftButton) return;
  if (!input_) {
    emit s->portClicked(block_->blockId(), QString::fromStdString(name_));
    s->beginLink(this);
  }
  e->accept();
}

// ---- BlockItem -----------------------------------------------------------------------------

BlockItem::BlockItem(const Block& block, bool hasFeedback)
    : id_(block.id()),
      name_(QString::fromStdString(block.name())),
      type_(QString::fromStdString(block.type())),
      colour_(categoryColour(block.info().category())),
      designerOnly_(block.info().has(DesignerOnly)) {
  setFlags(ItemIsMovable | ItemIsSelectable | ItemSendsGeometryChanges);
  setToolTip(QString::fromStdString(block.type() + "\n" + block.info().description));
  std::vector<PortSpec> ins = block.inputs();
  if (hasFeedback) ins.push_back({FeedbackInput, type::Double, "The criterion of the feedback loop", true});
  std::vector<PortSpec> outs = block.outputs();
  if (hasFeedback) outs.push_back({HistoryOutput, type::Table, "The feedback loop's history"});
  std::size_t rows = std::max(ins.size(), outs.size());
  height_ = bodyHeight_ = kHeader + 8 + static_cast<double>(std::max<std::size_t>(rows, 1)) * kRow + 14;
  for (std::size_t i = 0; i < ins.size(); ++i) {
    auto* pi = new PortItem(this, true, static_cast<int>(i), ins[i]);
    pi->setPos(0, kHeader + 8 + (static_cast<double>(i) + 0.5) * kRow);
    ports_.push_back(pi);
  }
  for (std::size_t i = 0; i < outs.size(); ++i) {
    auto* po = new PortItem(this, false, static_cast<int>(i), outs[i]);
    po->setPos(width_, kHeader + 8 + (static_cast<double>(i) + 0.5) * kRow);
    ports_.push_back(po);
  }
}

QRectF BlockItem::thumbnailRect() const {
  if (thumbnail_.isNull()) return {};
  // Centred under the ports, above the footer line.
  const double top = bodyHeight_ - 14 + 2;
  return {(width_ - thumbnail_.width()) / 2.0, top, static_cast<double>(thumbnail_.width()), static_cast<double>(thumbnail_.height())};
}

void BlockItem::setThumbnail(const QImage& image) {
  const double h = image.isNull() ? bodyHeight_ : bodyHeight_ + image.height() + 6;
  if (h != height_) prepareGeometryChange();
  thumbnail_ = image;
  height_ = h;
  update();
}

QRectF BlockItem::boundingRect() const { return {-8, -4, width_ + 16, height_ + 8}; }

void BlockItem::paint(QPainter* p, const QStyleOptionGraphicsItem* opt, QWidget*) {
  QRectF body(0, 0, width_, height_);
  bool selected = opt->state & QStyle::State_Selected;
  if (QStyleOptionGraphicsItem::levelOfDetailFromTransform(p->worldTransform()) < kDetailZoom) {
    p->setPen(selected ? QPen(QColor("#ffd54f"), 0) : Qt::NoPen);
    p->setBrush(QColor("#2b2b2b"));
    p->drawRect(body);
    p->fillRect(QRectF(0, 0, width_, kHeader), designerOnly_ ? colour_.darker(140) : colour_);
    p->fillRect(QRectF(width_ - 18, 4, 14, 14), statusColour(status_));
    return;
  }
  p->setRenderHint(QPainter::Antialiasing);
  p->setPen(QPen(selected ? QColor("#ffd54f") : QColor("#101010"), selected ? 2.5 : 1));
  p->setBrush(QColor("#2b2b2b"));
  p->drawRoundedRect(body, 6, 6);
  QRectF header(0, 0, width_, kHeader);
  p->setBrush(designerOnly_ ? colour_.darker(140) : colour_);
  p->setPen(Qt::NoPen);
  p->drawRoundedRect(header, 6, 6);
  p->drawRect(QRectF(0, kHeader - 6, width_, 6));
  p->setPen(QColor("#101010"));
  QFont f = p->font();
  f.setBold(true);
  f.setPointSizeF(9);
  p->setFont(f);
  p->drawText(header.adjusted(8, 0, -22, 0), Qt::AlignVCenter | Qt::AlignLeft, name_);
  // status badge
  p->setBrush(statusColour(status_));
  p->setPen(QPen(QColor("#101010"), 1));
  p->drawEllipse(QPointF(width_ - 11, kHeader / 2), 5.5, 5.5);
  f.setBold(false);
  f.setPointSizeF(7.5);
  p->setFont(f);
  p->setPen(QColor("#cfcfcf"));
  for (PortItem* port : ports_) {
    QPointF at = port->pos();
    QRectF r = port->isInput() ? QRectF(10, at.y() - kRow / 2, width_ / 2, kRow)
                               : QRectF(width_ / 2 - 10, at.y() - kRow / 2, width_ / 2, kRow);
    p->drawText(r, Qt::AlignVCenter | (port->isInput() ? Qt::AlignLeft : Qt::AlignRight),
                QString::fromStdString(port->name()));
  }
  if (!thumbnail_.isNull()) {
    const QRectF r = thumbnailRect();
    p->drawImage(r, thumbnail_);
    p->setPen(QPen(QColor("#101010"), 1));
    p->setBrush(Qt::NoBrush);
    p->drawRect(r);
  }
  p->setPen(QColor("#9e9e9e"));
  QString foot = type_;
  if (designerOnly_) foot += "  (designer only)";
  if (!note_.isEmpty()) {
    p->drawText(QRectF(8, height_ - 15, width_ - 16, 13), Qt::AlignLeft | Qt::AlignVCenter, foot);
    p->setPen(QColor("#ef5350"));
    QFont bold = p->font();
    bold.setBold(true);
    p->setFont(bold);
    p->drawText(QRectF(8, height_ - 15, width_ - 16, 13), Qt::AlignRight | Qt::AlignVCenter, note_);
    return;
  }
  // A failure before the block ran (the net did not validate) has no time.
  if (status_ == BlockStatus::Done || (status_ == BlockStatus::Failed && ns_ > 0))
    foot += QString("  %1 ms").arg(static_cast<double>(ns_) / 1e6, 0, 'f', ns_ < 10000000 ? 2 : 0);
  p->drawText(QRectF(8, height_ - 15, width_ - 16, 13), Qt::AlignLeft | Qt::AlignVCenter, foot);
}

QPointF BlockItem::badgeCentre() const { return {width_ - 11, kHeader / 2}; }

void BlockItem::setStatus(BlockStatus s, qint64 ns) {
  status_ = s;
  if (s != BlockStatus::Running) ns_ = ns;
  if ((s == BlockStatus::Running || s == BlockStatus::Done) && !note_.isEmpty()) setNote({}, {});
  update();
}

void BlockItem::setNote(const QString& note, const QString& tip) {
  note_ = note;
  setToolTip(tip);
  update();
}

PortItem* BlockItem::port(bool input, const std::string& name) const {
  for (PortItem* p : ports_)
    if (p->isInput() == input && p->name() == name) return p;
  return nullptr;
}

QVariant BlockItem::itemChange(GraphicsItemChange change, const QVariant& value) {
  if (change == ItemPositionHasChanged && scene()) static_cast<NetScene*>(scene())->drawLinksOf(id_);
  return QGraphicsItem::itemChange(change, value);
}

void BlockItem::mouseReleaseEvent(QGraphicsSceneMouseEvent* e) {
  QGraphicsItem::mouseReleaseEvent(e);
  auto* s = static_cast<NetScene*>(scene());
  std::vector<std::pair<int, QPointF>> moves;
  for (QGraphicsItem* it : s->selectedItems())
    if (auto* b = dynamic_cast<BlockItem*>(it)) moves.emplace_back(b->blockId(), b->pos());
  if (moves.empty()) moves.emplace_back(id_, pos());
  emit s->requestMove(moves);
}

void BlockItem::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* e) {
  QGraphicsItem::mouseDoubleClickEvent(e);
  emit static_cast<NetScene*>(scene())->blockDoubleClicked(id_);
}

void BlockItem::contextMenuEvent(QGraphicsSceneContextMenuEvent* e) {
  if (!isSelected()) {
    scene()->clearSelection();
    setSelected(true);
  }
  emit static_cast<NetScene*>(scene())->blockContextMenu(id_, e->screenPos());
  e->accept();
}

// ---- NetScene ------------------------------------------------------------------------------

namespace {
// A link on the canvas: a click near it selects it (a band of a few pixels around the curve),
// a selected link is drawn wider and lighter.
class LinkItem : public QGraphicsPathItem {
 public:
  LinkItem(const QPainterPath& path, const QPen& pen, Link link) : QGraphicsPathItem(path), link_(std::move(link)) {
    setPen(pen);
    setFlag(ItemIsSelectable);
  }
  const Link& link() const { return link_; }
  QPainterPath shape() const override {
    QPainterPathStroker band;
    band.setWidth(10);
    return band.createStroke(path());
  }
  QRectF boundingRect() const override { return shape().boundingRect(); }
  void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override {
    QPen pen = this->pen();
    if (isSelected()) {
      pen.setWidthF(pen.widthF() + 2.5);
      pen.setColor(pen.color().lighter(150));
    }
    p->setPen(pen);
    p->setBrush(Qt::NoBrush);
    p->drawPath(path());
  }

 private:
  Link link_;
};
}  // namespace


NetScene::NetScene(QObject* parent) : QGraphicsScene(parent) {
  setBackgroundBrush(QColor("#1e1e1e"));
  // A fixed, large canvas: adding or removing a block never scrolls the view.
  setSceneRect(-20000, -20000, 40000, 40000);
}

NetScene::~NetScene() {
  if (net_ && observer_) const_cast<Net*>(net_)->unobserve(observer_);
}

void NetScene::setNet(const Net* net) {
  if (net != net_) {
    if (net_ && observer_) const_cast<Net*>(net_)->unobserve(observer_);
    observer_ = 0;
    thumbs_.clear();  // another net: its pictures are not this one's
    notes_.clear();
    // The net tells what changes; sync() updates the items concerned. (The scene only reads
    // the net; observing is not an edit.)
    if (net)
      observer_ = const_cast<Net*>(net)->observe([this](const NetChange& c) {
        if (c.kind == NetChange::Kind::Destroyed) {  // (the window replaced the net shown)
          net_ = nullptr;
          observer_ = 0;
          changes_.clear();
        } else if (changes_.size() < 10000) {
          changes_.push_back(c);
        } else {  // a long time without sync(): read it all again then
          changes_.assign(1, NetChange{NetChange::Kind::Replaced, 0, {}, {}});
        }
      });
  }
  net_ = net;
  rebuild();
}

void NetScene::rebuild() {
  dragFrom_ = nullptr;
  dragLine_ = nullptr;
  changes_.clear();
  links_.clear();
  blocks_.clear();
  clear();
  if (!net_) return;
  for (int id : net_->blockIds()) addBlockItem(id);
  for (const Link& l : net_->links()) addLinkItem(l);
}

BlockItem* NetScene::addBlockItem(int id) {
  const Block* block = net_->block(id);
  if (!block) return nullptr;
  auto* item = new BlockItem(*block, net_->feedback(id) != nullptr);
  ++built_;
  touched_.insert(id);
  auto [x, y] = net_->position(id);
  item->setPos(x, y);
  addItem(item);
  blocks_[id] = item;
  if (auto t = thumbs_.find(id); t != thumbs_.end()) item->setThumbnail(t->second);
  if (auto n = notes_.find(id); n != notes_.end()) item->setNote(n->second.first, n->second.second);
  for (PortItem* port : item->ports())
    if (port->isInput()) port->setMissing(!port->isOptional() && !net_->linkInto(id, port->name()));
  return item;
}

void NetScene::removeBlockItem(int id) {
  auto it = blocks_.find(id);
  if (it == blocks_.end()) return;
  for (auto l = links_.begin(); l != links_.end();) {  // what is drawn to and from it
    if (l->first.first == id || static_cast<LinkItem*>(l->second)->link().fromBlock == id) {
      delete l->second;
      l = links_.erase(l);
    } else {
      ++l;
    }
  }
  if (dragFrom_ && dragFrom_->block() == it->second) dragFrom_ = nullptr;
  delete it->second;
  blocks_.erase(it);
  touched_.insert(id);
}

void NetScene::markMissing(int id) {
  if (BlockItem* b = blockItem(id))
    for (PortItem* port : b->ports())
      if (port->isInput()) port->setMissing(!port->isOptional() && !net_->linkInto(id, port->name()));
}

void NetScene::sync() {
  if (!net_) {
    rebuild();  // (the net is gone: nothing to show)
    return;
  }
  std::vector<NetChange> changes = std::move(changes_);
  changes_.clear();
  touched_.clear();
  std::vector<int> keep = selectedBlocks();
  std::vector<Link> keepLinks = selectedLinks();
  bool all = false;
  std::set<int> rebuilt;  // blocks whose item is made again (their ports or rule changed)
  for (const NetChange& c : changes) all = all || c.kind == NetChange::Kind::Replaced;
  if (all) {
    rebuild();
  } else {
    for (const NetChange& c : changes) {
      using K = NetChange::Kind;
      switch (c.kind) {
        case K::BlockAdded:
          if (!blockItem(c.block)) addBlockItem(c.block);
          break;
        case K::BlockRemoved:
          removeBlockItem(c.block);
          break;
        case K::BlockRenamed:
        case K::PortsChanged:
        case K::FeedbackChanged:
          rebuilt.insert(c.block);
          break;
        case K::BlockMoved:
          if (BlockItem* b = blockItem(c.block)) {
            auto [x, y] = net_->position(c.block);
            if (b->pos() != QPointF(x, y)) b->setPos(x, y);  // (a drag put it there already)
            touched_.insert(c.block);
          }
          break;
        case K::ParamChanged:
          if (BlockItem* b = blockItem(c.block)) {
            b->update();
            touched_.insert(c.block);
          }
          break;
        case K::LinkAdded:
          addLinkItem(c.link);
          markMissing(c.link.toBlock);
          break;
        case K::LinkRemoved:
          if (auto it = links_.find({c.link.toBlock, c.link.toPort}); it != links_.end()) {
            delete it->second;
            links_.erase(it);
          }
          markMissing(c.link.toBlock);
          break;
        case K::ExposedChanged:
        case K::Replaced:
        case K::Destroyed:
          break;
      }
    }
    for (int id : rebuilt) {
      if (!net_->block(id)) continue;
      removeBlockItem(id);
      addBlockItem(id);
      for (const Link& l : net_->links())
        if (l.fromBlock == id || l.toBlock == id) addLinkItem(l);
    }
  }
  // The selection as it was (only items made again lost it; reselecting unchanged items would
  // rebuild the property editor the user may be typing in).
  std::vector<int> now = selectedBlocks();
  std::sort(now.begin(), now.end());
  std::sort(keep.begin(), keep.end());
  std::erase_if(keep, [&](int id) { return !blockItem(id); });
  if (now != keep) selectBlocks(keep);
  for (const Link& l : keepLinks)
    if (auto it = links_.find({l.toBlock, l.toPort}); it != links_.end() && !it->second->isSelected())
      it->second->setSelected(true);
}

void NetScene::selectBlocks(const std::vector<int>& ids) {
  clearSelection();
  for (int id : ids)
    if (BlockItem* b = blockItem(id)) b->setSelected(true);
}

BlockItem* NetScene::blockItem(int id) const {
  auto it = blocks_.find(id);
  return it == blocks_.end() ? nullptr : it->second;
}

std::vector<int> NetScene::selectedBlocks() const {
  std::vector<int> ids;
  for (QGraphicsItem* it : selectedItems())
    if (auto* b = dynamic_cast<BlockItem*>(it)) ids.push_back(b->blockId());
  return ids;
}

void NetScene::setStatus(int id, BlockStatus s, qint64 ns) {
  if (s == BlockStatus::Running || s == BlockStatus::Done) notes_.erase(id);
  if (BlockItem* b = blockItem(id)) b->setStatus(s, ns);
}

void NetScene::setNote(int id, const QString& note, const QString& tip) {
  if (note.isEmpty())
    notes_.erase(id);
  else
    notes_[id] = {note, tip};
  if (BlockItem* b = blockItem(id)) b->setNote(note, tip);
}

void NetScene::clearStatus() {
  notes_.clear();
  for (auto& [id, b] : blocks_) {
    b->setStatus(BlockStatus::Idle, 0);
    b->setNote({}, {});
  }
}

void NetScene::setThumbnails(bool on) {
  thumbnails_ = on;
  if (on) return;
  thumbs_.clear();
  for (auto& [id, b] : blocks_) b->setThumbnail({});
}

void NetScene::setThumbnail(int id, const QImage& image) {
  if (!thumbnails_) return;
  if (image.isNull())
    thumbs_.erase(id);
  else
    thumbs_[id] = image;
  if (BlockItem* b = blockItem(id)) b->setThumbnail(image);
}


std::vector<Link> NetScene::selectedLinks() const {
  std::vector<Link> out;
  for (QGraphicsItem* it : selectedItems())
    if (auto* l = dynamic_cast<LinkItem*>(it)) out.push_back(l->link());
  return out;
}

QGraphicsPathItem* NetScene::linkItem(int toBlock, const std::string& toPort) const {
  auto it = links_.find({toBlock, toPort});
  return it == links_.end() ? nullptr : it->second;
}

namespace {
// The curve of a link from output anchor `a` to input anchor `b`.
QPainterPath linkPath(QPointF a, QPointF b) {
  const double dx = std::max(40.0, std::abs(b.x() - a.x()) / 2);
  QPainterPath path(a);
  path.cubicTo(a + QPointF(dx, 0), b - QPointF(dx, 0), b);
  return path;
}
}  // namespace

void NetScene::addLinkItem(const Link& l) {
  if (auto old = links_.find({l.toBlock, l.toPort}); old != links_.end()) {
    delete old->second;
    links_.erase(old);
  }
  BlockItem* from = blockItem(l.fromBlock);
  BlockItem* to = blockItem(l.toBlock);
  if (!from || !to) return;
  PortItem* out = from->port(false, l.fromPort);
  PortItem* in = to->port(true, l.toPort);
  if (!out || !in) return;
  auto* item = new LinkItem(linkPath(out->anchor(), in->anchor()),
                            QPen(typeColour(out->typeId()), l.feedback ? 2.5 : 2, l.feedback ? Qt::DashLine : Qt::SolidLine), l);
  addItem(item);
  item->setZValue(-1);
  item->setToolTip(QString::fromStdString(l.fromPort + " -> " + l.toPort) + "\n" +
                   QObject::tr("Click to select the link, Delete to remove it"));
  links_[{l.toBlock, l.toPort}] = item;
}

void NetScene::drawLinksOf(int id) {
  for (auto& [key, item] : links_) {
    const Link& l = static_cast<LinkItem*>(item)->link();
    if (l.fromBlock != id && l.toBlock != id) continue;
    BlockItem* from = blockItem(l.fromBlock);
    BlockItem* to = blockItem(l.toBlock);
    PortItem* out = from ? from->port(false, l.fromPort) : nullptr;
    PortItem* in = to ? to->port(true, l.toPort) : nullptr;
    if (out && in) item->setPath(linkPath(out->anchor(), in->anchor()));
  }
}

void NetScene::beginLink(PortItem* port) {
  dragFrom_ = port;
  dragLine_ = addPath(QPainterPath(), QPen(typeColour(port->typeId()), 2, Qt::DashLine));
  // Highlight every input that could take this output.
  for (auto& [id, b] : blocks_)
    for (PortItem* p : b->ports())
      if (p->isInput() && b != port->block()) {
        Link l{port->block()->blockId(), port->name(), b->blockId(), p->name(), p->name() == FeedbackInput};
        p->setHighlight(net_->checkLink(l).empty() ? 1 : -1);
      }
}

void NetScene::mouseMoveEvent(QGraphicsSceneMouseEvent* e) {
  if (dragFrom_ && dragLine_) {
    QPointF a = dragFrom_->anchor(), b = e->scenePos();
    QPainterPath path(a);
    double dx = std::max(40.0, std::abs(b.x() - a.x()) / 2);
    path.cubicTo(a + QPointF(dx, 0), b - QPointF(dx, 0), b);
    dragLine_->setPath(path);
    return;
  }
  QGraphicsScene::mouseMoveEvent(e);
}

void NetScene::mouseReleaseEvent(QGraphicsSceneMouseEvent* e) {
  if (dragFrom_) {
    // The port that started the drag grabbed the mouse; let go of it before the scene changes.
    if (QGraphicsItem* g = mouseGrabberItem()) g->ungrabMouse();
    endLink(e->scenePos());
    return;
  }
  QGraphicsScene::mouseReleaseEvent(e);
}

void NetScene::endLink(QPointF at) {
  PortItem* from = dragFrom_;
  dragFrom_ = nullptr;
  if (dragLine_) {
    removeItem(dragLine_);
    delete dragLine_;
    dragLine_ = nullptr;
  }
  for (auto& [id, b] : blocks_)
    for (PortItem* p : b->ports()) p->setHighlight(0);
  PortItem* target = nullptr;
  for (QGraphicsItem* it : items(at))
    if (auto* p = dynamic_cast<PortItem*>(it); p && p->isInput()) target = p;
  if (!target) {
    // Dropped on a block's body: its first free input that can take the link.
    for (QGraphicsItem* it : items(at)) {
      auto* b = dynamic_cast<BlockItem*>(it);
      if (!b || b == from->block()) continue;
      std::string refusal;
      for (PortItem* p : b->ports()) {
        if (!p->isInput() || p->name() == FeedbackInput || net_->linkInto(b->blockId(), p->name())) continue;
        Link l{from->block()->blockId(), from->name(), b->blockId(), p->name(), false};
        std::string why = net_->checkLink(l);
        if (why.empty()) {
          emit requestLink(l);
          return;
        }
        if (refusal.empty()) refusal = why;
      }
      const Block* blk = net_->block(b->blockId());
      emit linkRefused(refusal.empty() ? QString("'%1' has no free input").arg(QString::fromStdString(blk ? blk->name() : ""))
                                       : QString::fromStdString(refusal));
      return;
    }
    // A short click on an output only selects it for the viewer; a drag that ends on empty
    // canvas asks which block to add there, linked to this output.
    QLineF drag(from->anchor(), at);
    if (drag.length() > 12 && items(at).isEmpty())
      emit linkDroppedOnCanvas(from->block()->blockId(), QString::fromStdString(from->name()),
                               QString::fromStdString(from->typeId()), at);
    return;
  }
  Link l{from->block()->blockId(), from->name(), target->block()->blockId(), target->name(),
         target->name() == FeedbackInput};
  std::string why = net_->checkLink(l);
  if (!why.empty()) {
    emit linkRefused(QString::fromStdString(why));
    return;
  }
  emit requestLink(l);
}

}  // namespace inet::designer
