#pragma once
// The Demos menu: one entry per demo net (nets/ of the source tree, share/imagenets/nets when
// installed), its description as the tooltip. The descriptions are read when the menu first
// opens, not when the Designer starts.

#include <QMenu>
#include <QString>

namespace inet::designer {

class DemosMenu : public QMenu {
  Q_OBJECT
 public:
  /// The demo nets of `folder`, sorted by name.
  explicit DemosMenu(const QString& folder, QWidget* parent = nullptr);
  const QString& folder() const { return folder_; }
  /// Reads the nets' descriptions into the tooltips (done when the menu first opens).
  void describe();

 signals:
  /// The user chose demo `path`.
  void openRequested(const QString& path);

 private:
  QString folder_;
  bool described_ = false;
};

/// Where the demo nets are: nets/ of the source tree in a build, share/imagenets/nets installed.
QString demoDirectory();

}  // namespace inet::designer
