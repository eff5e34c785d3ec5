// A client in a process of its own for the remote tests: watches one port of an engine and
// prints a line per value ("value PASS DESCRIPTION"), until killed or the stream ends.
#include <iostream>
#include <thread>

#include "logicnet/RemoteClient.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: inet_remote_watch_client ADDRESS BLOCK.PORT\n";
    return 2;
  }
  inet::remote::Client c(argv[1]);
  std::atomic<bool> ended{false};
  inet::remote::WatchHandler h;
  h.value = [](const inet::remote::RemoteValue& v) { std::cout << "value " << v.pass << " " << v.description << std::endl; };
  h.ended = [&](const std::string& why) {
    std::cout << "ended " << why << std::endl;
    ended = true;
  };
  auto w = c.watch({.ports = {argv[2]}, .encoding = inet::remote::ImageEncoding::Raw}, h);
  while (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return 0;
}
