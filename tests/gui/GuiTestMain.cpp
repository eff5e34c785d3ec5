// main() of the GUI test programs: QTest's own options and function names, over every class the
// program registered (see GuiTestMain.h).

#include "GuiTestMain.h"

#include <QApplication>
#include <QByteArray>
#include <QMetaMethod>
#include <QTest>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

namespace inet::designer::test {
namespace {

struct TestClass {
  const QMetaObject* meta;
  std::unique_ptr<QObject> (*make)();
};

std::vector<TestClass>& testClasses() {
  static std::vector<TestClass> all;
  return all;
}

/// What QTest runs as a test function: a private slot without parameters that is none of the
/// fixture's slots and no data function.
bool isTestFunction(const QMetaMethod& m) {
  if (m.access() != QMetaMethod::Private || m.methodType() != QMetaMethod::Slot || m.parameterCount() != 0 ||
      m.returnType() != QMetaType::Void)
    return false;
  const QByteArray name = m.name();
  return !name.isEmpty() && !name.endsWith("_data") && name != "initTestCase" && name != "cleanupTestCase" &&
         name != "init" && name != "cleanup";
}

bool isSerial(const QMetaMethod& m) { return QByteArray(m.tag()).split(' ').contains("INET_RUN_SERIAL"); }

/// The test functions of `meta` (its base classes' too: QTest runs them), in declaration order.
std::vector<QMetaMethod> functionsOf(const QMetaObject& meta) {
  std::vector<QMetaMethod> out;
  for (int i = 0; i < meta.methodCount(); ++i)
    if (isTestFunction(meta.method(i))) out.push_back(meta.method(i));
  return out;
}

bool hasFunction(const QMetaObject& meta, const QByteArray& name) {
  const std::vector<QMetaMethod> all = functionsOf(meta);
  return std::any_of(all.begin(), all.end(), [&](const QMetaMethod& m) { return m.name() == name; });
}

/// QTest's options that take the next argument as their value.
bool takesValue(const char* option) {
  static const char* const withValue[] = {"-o",           "-eventdelay", "-keydelay", "-mousedelay",   "-maxwarnings",
                                          "-seed",        "-iterations", "-median",   "-minimumvalue", "-minimumtotal",
                                          "-perfcounter", "-repeat"};
  return std::any_of(std::begin(withValue), std::end(withValue),
                     [&](const char* o) { return std::strcmp(o, option) == 0; });
}

/// Prints the test functions of every class ("name()" a line, as QTest's -functions); only the
/// serial ones when `serialOnly`. Fails on a name that two classes share (their ctest tests
/// would have one name).
int listFunctions(const std::vector<TestClass>& classes, bool serialOnly) {
  std::vector<QByteArray> seen;
  for (const TestClass& c : classes)
    for (const QMetaMethod& m : functionsOf(*c.meta)) {
      if (std::find(seen.begin(), seen.end(), m.name()) != seen.end()) {
        std::fprintf(stderr, "Test function %s() of %s is also in another class of this program\n",
                     m.name().constData(), c.meta->className());
        return 1;
      }
      seen.push_back(m.name());
      if (!serialOnly || isSerial(m)) std::printf("%s\n", m.methodSignature().constData());
    }
  return 0;
}

}  // namespace

bool registerTestClass(const QMetaObject& meta, std::unique_ptr<QObject> (*make)()) {
  testClasses().push_back({&meta, make});
  return true;
}

}  // namespace inet::designer::test

int main(int argc, char** argv) {
  using namespace inet::designer::test;
  QApplication app(argc, argv);                       // takes its own options (-platform ...) out of argv
  QApplication::setAttribute(Qt::AA_Use96Dpi, true);  // as QTEST_MAIN
  std::vector<TestClass> classes = testClasses();
  // Static initialisers register in link order: sort, so that a full run has one order.
  std::sort(classes.begin(), classes.end(), [](const TestClass& a, const TestClass& b) {
    return std::strcmp(a.meta->className(), b.meta->className()) < 0;
  });
  if (classes.empty()) {
    std::fprintf(stderr, "%s: no test class registered (INET_GUI_TEST_CLASS)\n", argv[0]);
    return 1;
  }

  std::vector<char*> options;                              // for every class
  std::vector<std::vector<char*>> chosen(classes.size());  // function names (name or name:tag), by class
  bool any = false;
  for (int i = 1; i < argc; ++i) {
    char* a = argv[i];
    if (std::strcmp(a, "-functions") == 0 || std::strcmp(a, "-serial-functions") == 0)
      return listFunctions(classes, std::strcmp(a, "-serial-functions") == 0);
    if (a[0] == '-') {
      options.push_back(a);
      if (takesValue(a) && i + 1 < argc) options.push_back(argv[++i]);
      continue;
    }
    const QByteArray name = QByteArray(a).split(':').front();
    std::size_t k = 0;
    while (k < classes.size() && !hasFunction(*classes[k].meta, name)) ++k;
    if (k == classes.size()) {
      std::fprintf(stderr, "Unknown test function: '%s'. Available functions:\n", name.constData());
      listFunctions(classes, false);
      return 1;
    }
    chosen[k].push_back(a);
    any = true;
  }

  int failed = 0;
  for (std::size_t k = 0; k < classes.size(); ++k) {
    if (any && chosen[k].empty()) continue;
    std::vector<char*> args{argv[0]};
    args.insert(args.end(), options.begin(), options.end());
    args.insert(args.end(), chosen[k].begin(), chosen[k].end());
    std::unique_ptr<QObject> tests = classes[k].make();
    failed += QTest::qExec(tests.get(), static_cast<int>(args.size()), args.data());
  }
  return std::min(failed, 127);
}
