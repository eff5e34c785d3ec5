// A robot application at its smallest: it links LogicNet alone (no vision library) and runs a
// net through Session, printing "ran: STATUS" or the error that kept the net from loading.
// Plug-ins bring whatever else their blocks need.
#include <exception>
#include <iostream>

#include "logicnet/Session.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: inet_core_only_run NET\n";
    return 2;
  }
  try {
    inet::Session s(argv[1]);
    const inet::RunResult r = s.run();
    std::cout << "ran: " << (r.status == inet::RunStatus::Done ? "done" : "not done") << "\n";
    for (const auto& f : r.failures) std::cout << f.text << "\n";
    for (const auto& p : r.problems) std::cout << p.text << "\n";
    return r.status == inet::RunStatus::Done ? 0 : 1;
  } catch (const std::exception& e) {
    std::cout << "error: " << e.what() << "\n";
    return 2;
  }
}
