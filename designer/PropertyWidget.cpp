#include "PropertyWidget.h"


#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include "logicnet/FeedbackStrategyRegistry.h"

namespace inet::designer {

PropertyWidget::PropertyWidget(QWidget* parent) : QWidget(parent) {
  auto* lay = new QVBoxLayout(this);
  title_ = new QLabel;
  title_->setWordWrap(true);
  lay->addWidget(title_);
  form_ = new QFormLayout;
  lay->addLayout(form_);
  lay->addStretch(1);
}

void PropertyWidget::setBlock(const Block* block) {
  rebuilding_ = true;
  struct Done {
    bool& flag;
    ~Done() { flag = false; }
  } done{rebuilding_};
  // The editors go later: this is often called from one of their own signals.
  while (form_->rowCount() > 0) {
    QFormLayout::TakeRowResult row = form_->takeRow(0);
    for (QLayoutItem* item : {row.labelItem, row.fieldItem}) {
      if (!item) continue;
      if (QWidget* w = item->widget()) {
        w->hide();
        w->setObjectName(QString());
        for (QWidget* c : w->findChildren<QWidget*>()) c->setObjectName(QString());
        w->deleteLater();
      }
      delete item;
    }
  }
  blockId_ = block ? block->id() : 0;
  if (!block) {
    title_->setText(tr("Select a block to edit its parameters."));
    return;
  }
  title_->setText(QString("<b>%1</b> &nbsp; <i>%2</i>").arg(QString::fromStdString(block->name()).toHtmlEscaped(),
                                                           QString::fromStdString(block->type()).toHtmlEscaped()));
  int id = block->id();
  auto* name = new QLineEdit(QString::fromStdString(block->name()));
  name->setObjectName("name");
  name->setToolTip(tr("Unique name of the block in the net: letters, digits, '_' and '-'"));
  connect(name, &QLineEdit::editingFinished, this, [this, id, name] { emit renamed(id, name->text()); });
  form_->addRow(tr("name"), name);
  for (const ParamSpec& p : block->params()) {
    QString pname = QString::fromStdString(p.name);
    QString tip = QString::fromStdString(p.doc + "\nAllowed: " + p.rangeText());
    const ParamValue& v = block->paramValue(p.name);
    QWidget* editor = nullptr;
    switch (p.kind) {
      case ParamKind::Int: {
        auto* s = new QSpinBox;
        double lo = std::max(p.min, static_cast<double>(std::numeric_limits<int>::min()));
        double hi = std::min(p.max, static_cast<double>(std::numeric_limits<int>::max()));
        s->setRange(static_cast<int>(lo), static_cast<int>(hi));
        s->setSingleStep(std::max(1, static_cast<int>(p.step)));
        s->setValue(static_cast<int>(std::get<std::int64_t>(v)));
        connect(s, &QSpinBox::editingFinished, this, [this, id, pname, s] { emit paramEdited(id, pname, QString::number(s->value())); });
        editor = s;
        break;
      }
      case ParamKind::Double: {
        auto* s = new QDoubleSpinBox;
        int decimals = p.step > 0 ? std::clamp(static_cast<int>(std::ceil(-std::log10(p.step))) + 1, 0, 8) : 4;
        s->setDecimals(decimals);
        s->setRange(p.min, p.max);
        s->setSingleStep(p.step > 0 ? p.step : 0.1);
        s->setValue(std::get<double>(v));
        connect(s, &QDoubleSpinBox::editingFinished, this, [this, id, pname, s] {
          emit paramEdited(id, pname, QString::fromStdString(formatParam(ParamValue{s->value()})));
        });
        editor = s;
        break;
      }
      case ParamKind::Bool: {
        auto* c = new QCheckBox;
        c->setChecked(std::get<bool>(v));
        connect(c, &QCheckBox::toggled, this, [this, id, pname](bool on) { emit paramEdited(id, pname, on ? "true" : "false"); });
        editor = c;
        break;
      }
      case ParamKind::Enum: {
        auto* c = new QComboBox;
        for (std::size_t k = 0; k < p.choices.size(); ++k) {
          c->addItem(QString::fromStdString(p.choices[k]));
          if (k < p.choiceDocs.size()) c->setItemData(static_cast<int>(k), QString::fromStdString(p.choiceDocs[k]), Qt::ToolTipRole);
        }
        c->setCurrentText(QString::fromStdString(std::get<std::string>(v)));
        connect(c, &QComboBox::currentTextChanged, this, [this, id, pname](const QString& t) { emit paramEdited(id, pname, t); });
        editor = c;
        break;
      }
      case ParamKind::String:
      case ParamKind::Path: {
        auto* w = new QWidget;
        auto* h = new QHBoxLayout(w);
        h->setContentsMargins(0, 0, 0, 0);
        auto* e = new QLineEdit(QString::fromStdString(std::get<std::string>(v)));
        e->setObjectName("param-" + pname);
        h->addWidget(e);
        connect(e, &QLineEdit::editingFinished, this, [this, id, pname, e] { emit paramEdited(id, pname, e->text()); });
        if (p.kind == ParamKind::Path) {
          auto* b = new QPushButton("…");
          b->setFixedWidth(28);
          QString filter = QString::fromStdString(p.fileFilter);
          connect(b, &QPushButton::clicked, this, [this, id, pname, e, filter] {
            QString f = QFileDialog::getOpenFileName(this, tr("Choose a file"), e->text(), filter);
            if (!f.isEmpty()) {
              e->setText(f);
              emit paramEdited(id, pname, f);
            }
          });
          h->addWidget(b);
        }
        editor = w;
        break;
      }
    }
    editor->setToolTip(tip);
    editor->setObjectName("param-" + pname);
    auto* label = new QLabel(pname);
    label->setToolTip(tip);
    label->setObjectName("label-" + pname);
    // Right-click on the label or the editor: offer the parameter on the sub-net block.
    for (QWidget* w : {static_cast<QWidget*>(label), editor}) {
      w->setContextMenuPolicy(Qt::CustomContextMenu);
      connect(w, &QWidget::customContextMenuRequested, this, [this, w, pname](const QPoint& at) {
        QMenu* m = paramMenu(pname);
        m->setAttribute(Qt::WA_DeleteOnClose);
        m->popup(w->mapToGlobal(at));
      });
    }
    form_->addRow(label, editor);
  }
  addFeedbackRows(*block);
}

QMenu* PropertyWidget::paramMenu(const QString& param) {
  auto* m = new QMenu(this);
  m->setObjectName("param-menu-" + param);
  const int id = blockId_;
  const ExposedParam* already = nullptr;
  if (net_)
    for (const ExposedParam& e : net_->exposedParams())
      if (e.block == id && e.param == param.toStdString()) already = &e;
  QAction* a = m->addAction(tr("Expose on the sub-net block"), this, [this, id, param] { emit exposeRequested(id, param); });
  a->setObjectName("expose");
  a->setToolTip(tr("A net that runs this net as a sub-net shows this parameter on its Net/SubNet block"));
  if (already) {
    a->setEnabled(false);
    a->setText(tr("Exposed on the sub-net block as '%1'").arg(QString::fromStdString(already->as)));
    QAction* back = m->addAction(tr("Stop exposing it"), this, [this, id, param] { emit unexposeRequested(id, param); });
    back->setObjectName("unexpose");
    back->setToolTip(tr("Sub-net blocks running this net lose the parameter '%1' (and a value set there) once it is saved")
                         .arg(QString::fromStdString(already->as)));
  }
  return m;
}

namespace {
bool drivable(const ParamSpec& p) { return p.isNumeric() || p.kind == ParamKind::Bool; }

// A parameter's whole range on its grid, as a new feedback rule starts with it.
FeedbackParam wholeRange(const ParamSpec& p) {
  FeedbackParam fp;
  fp.name = p.name;
  fp.from = std::max(p.min, -1e6);
  fp.to = std::min(p.max, 1e6);
  fp.step = p.kind == ParamKind::Bool ? 1 : (p.step > 0 ? p.step : (fp.to - fp.from) / 100);
  if (!(fp.step > 0)) fp.step = 1;
  return fp;
}

QDoubleSpinBox* numberBox(double lo, double hi, double value, const QString& name, const QString& tip) {
  auto* s = new QDoubleSpinBox;
  s->setDecimals(6);
  s->setRange(lo, hi);
  s->setValue(value);
  s->setObjectName(name);
  s->setToolTip(tip);
  return s;
}

// A rule that now drives more parameters than its strategy can takes the first registered
// strategy that can (nelder-mead among the built-ins), preferring one that supports its
// objective; an objective the strategy does not support becomes minimize.
void fitStrategy(FeedbackRule& r) {
  const auto& registry = FeedbackStrategyRegistry::global();
  auto strategy = registry.find(r.strategy);
  if (!strategy || strategy->maxParameters() < r.params.size()) {
    std::shared_ptr<const FeedbackStrategy> pick, fits;
    for (const auto& s : registry.all()) {
      if (s->maxParameters() < r.params.size()) continue;
      if (!pick) pick = s;
      if (!fits && s->supports(r.objective)) fits = s;
    }
    strategy = fits ? fits : pick;
    if (strategy) r.strategy = strategy->name();
  }
  if (strategy && !strategy->supports(r.objective)) r.objective = Objective::Minimize;
}
}  // namespace

// The block's feedback loop (docs/feedback.md): a check box makes or removes the rule; its
// objective, strategy, bounds and driven parameters are edited here, each change one undoable
// edit. The criterion is linked into the block's 'feedback' input on the canvas.
void PropertyWidget::addFeedbackRows(const Block& block) {
  if (!net_ || net_->block(block.id()) != &block) return;
  std::vector<const ParamSpec*> numeric;
  for (const ParamSpec& p : block.params())
    if (drivable(p)) numeric.push_back(&p);
  if (numeric.empty()) return;
  const FeedbackRule* current = net_->feedback(block.id());
  const int id = block.id();

  auto* title = new QLabel(tr("<b>Feedback loop</b>"));
  title->setToolTip(tr("Tune parameters of this block until a criterion computed downstream is good: link the "
                       "evaluator's number into this block's 'feedback' input"));
  auto* on = new QCheckBox(tr("tune parameters by feedback"));
  on->setObjectName("feedback-enabled");
  on->setChecked(current != nullptr);
  connect(on, &QCheckBox::toggled, this, [this, id, first = numeric.front()](bool checked) {
    if (!checked) {
      emit feedbackRemoved(id);
      return;
    }
    FeedbackRule r;
    r.block = id;
    r.objective = Objective::Minimize;
    r.strategy = Strategy::Sweep;
    r.params = {wholeRange(*first)};
    const FeedbackParam& fp = r.params.front();
    r.maxIterations = static_cast<int>(std::min(1e6, std::floor((fp.to - fp.from) / fp.step) + 11));
    emit feedbackEdited(r);
  });
  form_->addRow(title, on);
  if (!current) return;

  FeedbackRule rule = *current;
  // Editors being taken down (hidden, so they lose the focus and finish editing) say nothing.
  auto changed = [this, id](FeedbackRule r) {
    if (blockId_ == id && !rebuilding_) emit feedbackEdited(std::move(r));
  };

  auto* objective = new QComboBox;
  objective->setObjectName("feedback-objective");
  for (auto o : {Objective::None, Objective::Goal, Objective::Minimize, Objective::Maximize}) objective->addItem(toString(o));
  objective->setCurrentText(toString(rule.objective));
  objective->setToolTip(tr("none: visit the values; goal: stop once the criterion is in [goal min, goal max]; "
                           "minimize / maximize the criterion"));
  connect(objective, &QComboBox::currentTextChanged, this, [rule, changed](const QString& t) {
    FeedbackRule r = rule;
    r.objective = objectiveFromString(t.toStdString()).value_or(r.objective);
    changed(r);
  });
  form_->addRow(tr("objective"), objective);

  // Every registered strategy, a plug-in's as well; each item's tooltip is its description.
  auto* strategy = new QComboBox;
  strategy->setObjectName("feedback-strategy");
  QStringList tips;
  for (const auto& s : FeedbackStrategyRegistry::global().all()) {
    const QString name = QString::fromStdString(s->name()), what = QString::fromStdString(s->description());
    strategy->addItem(name);
    strategy->setItemData(strategy->count() - 1, what, Qt::ToolTipRole);
    tips << name + ": " + what;
  }
  if (strategy->findText(QString::fromStdString(rule.strategy)) < 0)  // shown as it is, not as another
    strategy->addItem(QString::fromStdString(rule.strategy));
  strategy->setCurrentText(QString::fromStdString(rule.strategy));
  strategy->setToolTip(tips.join("; "));
  connect(strategy, &QComboBox::currentTextChanged, this, [rule, changed](const QString& t) {
    FeedbackRule r = rule;
    r.strategy = t.toStdString();
    changed(r);
  });
  form_->addRow(tr("strategy"), strategy);

  auto* bound = new QSpinBox;
  bound->setObjectName("feedback-max-iterations");
  bound->setRange(1, 100000000);
  bound->setValue(rule.maxIterations);
  bound->setToolTip(tr("Every loop stops after this many re-runs at the latest"));
  connect(bound, &QSpinBox::editingFinished, this, [rule, changed, bound] {
    FeedbackRule r = rule;
    r.maxIterations = bound->value();
    changed(r);
  });
  form_->addRow(tr("max iterations"), bound);

  auto* limit = numberBox(0, 1e6, rule.timeLimit, "feedback-time-limit", tr("Seconds; 0 for no time limit"));
  connect(limit, &QDoubleSpinBox::editingFinished, this, [rule, changed, limit] {
    FeedbackRule r = rule;
    r.timeLimit = limit->value();
    changed(r);
  });
  form_->addRow(tr("time limit (s)"), limit);

  if (rule.objective == Objective::Goal) {
    auto* gmin = numberBox(-1e12, 1e12, rule.goalMin, "feedback-goal-min", tr("The loop stops once the criterion is at least this..."));
    auto* gmax = numberBox(-1e12, 1e12, rule.goalMax, "feedback-goal-max", tr("...and at most this"));
    auto edited = [rule, changed, gmin, gmax] {
      FeedbackRule r = rule;
      r.goalMin = gmin->value();
      r.goalMax = gmax->value();
      changed(r);
    };
    connect(gmin, &QDoubleSpinBox::editingFinished, this, edited);
    connect(gmax, &QDoubleSpinBox::editingFinished, this, edited);
    form_->addRow(tr("goal min"), gmin);
    form_->addRow(tr("goal max"), gmax);
  }

  QStringList ignored;
  for (double v : rule.ignore) ignored << QString::fromStdString(formatParam(ParamValue{v}));
  auto* ignore = new QLineEdit(ignored.join(' '));
  ignore->setObjectName("feedback-ignore");
  ignore->setToolTip(tr("Criterion values that never count, separated by spaces (e.g. 0)"));
  connect(ignore, &QLineEdit::editingFinished, this, [rule, changed, ignore] {
    FeedbackRule r = rule;
    r.ignore.clear();
    for (const QString& t : ignore->text().split(' ', Qt::SkipEmptyParts)) {
      bool ok = false;
      double v = t.toDouble(&ok);
      if (ok) r.ignore.push_back(v);
    }
    changed(r);
  });
  form_->addRow(tr("ignore"), ignore);

  // One row per driven parameter of this block: from, to, step, initial (empty: none).
  for (std::size_t k = 0; k < rule.params.size(); ++k) {
    const FeedbackParam& fp = rule.params[k];
    const Block* owner = net_->block(fp.block ? fp.block : id);
    const ParamSpec* spec = owner ? owner->findParam(fp.name) : nullptr;
    QString pname = QString::fromStdString(owner && owner != &block ? owner->name() + "." + fp.name : fp.name);
    auto* row = new QWidget;
    auto* h = new QHBoxLayout(row);
    h->setContentsMargins(0, 0, 0, 0);
    double lo = spec ? std::max(spec->min, -1e9) : -1e9, hi = spec ? std::min(spec->max, 1e9) : 1e9;
    auto* from = numberBox(lo, hi, fp.from, "feedback-from-" + pname, tr("First value"));
    auto* to = numberBox(lo, hi, fp.to, "feedback-to-" + pname, tr("Last value"));
    auto* step = numberBox(1e-9, std::max(1e-9, hi - lo), fp.step, "feedback-step-" + pname, tr("Step between values"));
    auto* initial = new QLineEdit(fp.initial ? QString::fromStdString(formatParam(ParamValue{*fp.initial})) : QString());
    initial->setObjectName("feedback-initial-" + pname);
    initial->setPlaceholderText(tr("initial"));
    initial->setToolTip(tr("The value of each run's first pass (bump-free start); empty: the current value"));
    auto* remove = new QPushButton("×");
    remove->setFixedWidth(24);
    remove->setToolTip(tr("Stop driving this parameter"));
    for (QWidget* w : std::initializer_list<QWidget*>{from, to, step, initial, remove}) h->addWidget(w);
    auto edited = [rule, changed, k, from, to, step, initial] {
      FeedbackRule r = rule;
      FeedbackParam& p = r.params[k];
      p.from = from->value();
      p.to = to->value();
      p.step = step->value();
      bool ok = false;
      double v = initial->text().toDouble(&ok);
      p.initial = ok ? std::optional<double>(v) : std::nullopt;
      changed(r);
    };
    for (QDoubleSpinBox* b : {from, to, step}) connect(b, &QDoubleSpinBox::editingFinished, this, edited);
    connect(initial, &QLineEdit::editingFinished, this, edited);
    connect(remove, &QPushButton::clicked, this, [this, rule, changed, k, id] {
      FeedbackRule r = rule;
      r.params.erase(r.params.begin() + static_cast<std::ptrdiff_t>(k));
      if (r.params.empty()) emit feedbackRemoved(id);
      else changed(r);
    });
    auto* label = new QLabel(tr("drives %1").arg(pname));
    label->setToolTip(tr("from, to, step, initial value"));
    form_->addRow(label, row);
  }
  // Another parameter to drive (nelder-mead tunes several at once): of this block, or of a
  // block upstream of the evaluator whose criterion comes back into this block's 'feedback'
  // input (the loop must reach it; the evaluator itself defines the criterion and is not
  // offered), listed as "block.parameter". A menu: it acts only on a choice, not while a
  // keyboard walks through the items.
  auto* more = new QPushButton(tr("drive another parameter…"));
  more->setObjectName("feedback-add-param");
  more->setToolTip(tr("Tune one more parameter in the same loop (strategy nelder-mead)"));
  auto* menu = new QMenu(more);
  menu->setObjectName("feedback-add-param-menu");
  more->setMenu(menu);
  auto isDriven = [&rule, id](int owner, const std::string& name) {
    for (const auto& fp : rule.params)
      if ((fp.block ? fp.block : id) == owner && fp.name == name) return true;
    return false;
  };
  auto offer = [this, menu, rule, changed](const QString& text, int owner, const std::string& param) {
    QAction* a = menu->addAction(text);
    a->setObjectName("drive-" + text);
    connect(a, &QAction::triggered, this, [this, rule, changed, owner, param] {
      const Block* ob = net_ ? net_->block(owner) : nullptr;
      const ParamSpec* spec = ob ? ob->findParam(param) : nullptr;
      if (!spec) return;
      FeedbackRule r = rule;
      FeedbackParam fp = wholeRange(*spec);
      fp.block = owner == r.block ? 0 : owner;
      r.params.push_back(fp);
      fitStrategy(r);
      changed(r);
    });
  };
  for (const ParamSpec* p : numeric)
    if (!isDriven(id, p->name)) offer(QString::fromStdString(p->name), id, p->name);
  std::set<int> upstream, evaluators;  // the blocks the criterion depends on
  for (const Link& l : net_->links())
    if (l.feedback && l.toBlock == id) evaluators.insert(l.fromBlock);
  std::vector<int> todo(evaluators.begin(), evaluators.end());
  while (!todo.empty()) {
    int b = todo.back();
    todo.pop_back();
    for (const Link& in : net_->links())
      if (!in.feedback && in.toBlock == b && upstream.insert(in.fromBlock).second) todo.push_back(in.fromBlock);
  }
  for (int other : net_->blockIds()) {
    if (other == id || !upstream.count(other) || evaluators.count(other)) continue;
    const Block* ob = net_->block(other);
    for (const ParamSpec& p : ob->params())
      if (drivable(p) && !isDriven(other, p.name)) offer(QString::fromStdString(ob->name() + "." + p.name), other, p.name);
  }
  if (!menu->isEmpty()) form_->addRow(QString(), more);
}

QString blockDocumentationHtml(const BlockInfo& info) {
  auto esc = [](const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); };
  QString h = QString("<h3>%1</h3><p>%2</p>").arg(esc(info.type), esc(info.description));
  auto ports = [&](const char* title, const std::vector<PortSpec>& ps) {
    if (ps.empty()) return;
    h += QString("<p><b>%1</b></p><ul>").arg(title);
    for (const auto& p : ps) h += QString("<li><b>%1</b> (%2) %3</li>").arg(esc(p.name), esc(p.type), esc(p.doc));
    h += "</ul>";
  };
  ports("Inputs", info.documentedInputs());
  ports("Outputs", info.outputs);
  if (!info.params.empty()) {
    h += "<p><b>Parameters</b></p><ul>";
    for (const auto& p : info.params)
      h += QString("<li><b>%1</b> (%2, default %3, %4) %5</li>")
               .arg(esc(p.name), toString(p.kind), esc(formatParam(p.defaultValue)), esc(p.rangeText()), esc(p.doc));
    h += "</ul>";
  }
  h += QString("<p>Reference: <code>docs/blocks/%1.md#%2</code></p>").arg(esc(info.referencePage()), esc(info.referenceAnchor()));
  return h;
}

}  // namespace inet::designer
