// Test helper: holds a QLockFile on argv[1] as a running Designer holds its autosave's lock,
// says "locked" (or "busy") on stdout, and waits until it is killed or its stdin closes.
// A process of its own, so that the test never forks a process that has threads.

#include <QCoreApplication>
#include <QLockFile>

#include <cstdio>
#include <unistd.h>

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  if (argc != 2) {
    std::fprintf(stderr, "usage: inet_lock_holder LOCKFILE\n");
    return 2;
  }
  QLockFile lock(QString::fromLocal8Bit(argv[1]));
  lock.setStaleLockTime(0);
  const bool ok = lock.tryLock(0);
  std::printf("%s\n", ok ? "locked" : "busy");
  std::fflush(stdout);
  if (!ok) return 1;
  char c;
  while (read(0, &c, 1) > 0) {
  }
  // Killed with SIGKILL, the lock file stays behind (stale); at the end of stdin it is released.
  return 0;
}
