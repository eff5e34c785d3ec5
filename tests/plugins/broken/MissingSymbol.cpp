// A plug-in that needs a symbol no library provides: loading it must fail cleanly.
#include <QObject>

#include "logicnet/PluginManager.h"

extern int inet_symbol_that_does_not_exist;
extern "C" int inet_function_that_does_not_exist();

class MissingSymbolPlugin : public QObject, public inet::Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "missing_symbol.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(inet::BlockRegistry&) override {
    inet_symbol_that_does_not_exist = inet_function_that_does_not_exist();
  }
};

#include "MissingSymbol.moc"
