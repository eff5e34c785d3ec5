#include "PropertyWidget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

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
    form_->addRow(label, editor);
  }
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
  ports("Inputs", info.inputs);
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
