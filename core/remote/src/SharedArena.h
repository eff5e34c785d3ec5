#pragma once
// Shared memory between an engine process and its owner (a memfd the owner makes and the engine
// inherits): large image payloads go there, and only their place travels through the socket.
//
// A ring of records, each a header (a 64-bit sequence number, the size) and the bytes. One
// process writes (the engine, under a lock of its own), the other reads: it copies the bytes
// out and checks that the record's sequence number is the one the message named, before and
// after the copy, so that a record the writer has overwritten meanwhile is refused, never
// half-read.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

namespace inet::remote {

class SharedArena {
 public:
  struct Ref {
    std::uint64_t offset = 0, size = 0, seq = 0;
  };
  /// Makes an anonymous shared memory file of `bytes` (memfd); its descriptor, or -1 with `why`.
  static int create(std::size_t bytes, std::string* why);
  /// Maps the file `fd` (not taken over: the caller closes it); throws inet::Error.
  SharedArena(int fd, bool writable);
  ~SharedArena();
  SharedArena(const SharedArena&) = delete;
  SharedArena& operator=(const SharedArena&) = delete;

  std::size_t size() const { return size_; }
  /// Writes a record of `bytes` that `fill` fills (given where); false when it cannot hold it.
  bool write(std::size_t bytes, const std::function<void(unsigned char*)>& fill, Ref& out);
  /// Copies the record `ref` names to `dst` (ref.size bytes); false when it is not there any more
  /// or `ref` is not one (a hostile message).
  bool read(const Ref& ref, void* dst) const;

 private:
  unsigned char* base_ = nullptr;
  std::size_t size_ = 0;
  bool writable_ = false;
  std::mutex m_;
  std::size_t cursor_ = 0;
  std::uint64_t seq_ = 0;
};

}  // namespace inet::remote
