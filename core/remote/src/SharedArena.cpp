#include "SharedArena.h"

#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "logicnet/Error.h"

namespace inet::remote {

namespace {

constexpr std::size_t kHeader = 16;  // sequence number, size
constexpr std::size_t kAlign = 64;

std::size_t aligned(std::size_t n) { return (n + kAlign - 1) / kAlign * kAlign; }

std::atomic_ref<std::uint64_t> seqAt(unsigned char* p) { return std::atomic_ref<std::uint64_t>(*reinterpret_cast<std::uint64_t*>(p)); }

}  // namespace

int SharedArena::create(std::size_t bytes, std::string* why) {
  const int fd = ::memfd_create("imagenets-values", MFD_CLOEXEC);
  if (fd < 0 || ::ftruncate(fd, static_cast<off_t>(bytes)) != 0) {
    if (why) *why = std::string("cannot make shared memory: ") + std::strerror(errno);
    if (fd >= 0) ::close(fd);
    return -1;
  }
  return fd;
}

SharedArena::SharedArena(int fd, bool writable) : writable_(writable) {
  struct stat st {};
  if (::fstat(fd, &st) != 0 || st.st_size < static_cast<off_t>(4 * kAlign))
    throw Error("the shared memory descriptor " + std::to_string(fd) + " is not a shared memory file of some size");
  size_ = static_cast<std::size_t>(st.st_size) / kAlign * kAlign;
  // Populated at once: a page touched for the first time costs a fault (some 10 us on a virtual
  // machine), 60 of them for a VGA image, as the ring goes round the first time.
  void* p = ::mmap(nullptr, size_, writable ? PROT_READ | PROT_WRITE : PROT_READ, MAP_SHARED | MAP_POPULATE, fd, 0);
  if (p == MAP_FAILED) throw Error(std::string("cannot map the shared memory: ") + std::strerror(errno));
  base_ = static_cast<unsigned char*>(p);
}

SharedArena::~SharedArena() {
  if (base_) ::munmap(base_, size_);
}

bool SharedArena::write(std::size_t bytes, const std::function<void(unsigned char*)>& fill, Ref& out) {
  if (!writable_) return false;
  const std::size_t need = aligned(kHeader + bytes);  // (every record starts aligned)
  if (need > size_ / 2) return false;  // (a record must leave room for the one being read)
  std::lock_guard lock(m_);
  if (cursor_ + need > size_) cursor_ = 0;
  unsigned char* at = base_ + cursor_;
  seqAt(at).store(0, std::memory_order_release);  // being written
  std::memcpy(at + 8, &bytes, sizeof(std::uint64_t));
  std::atomic_thread_fence(std::memory_order_release);
  fill(at + kHeader);
  const std::uint64_t seq = ++seq_;
  seqAt(at).store(seq, std::memory_order_release);
  out = {cursor_, bytes, seq};
  cursor_ += need;
  return true;
}

bool SharedArena::read(const Ref& ref, void* dst) const {
  if (ref.seq == 0 || ref.offset % kAlign != 0 || ref.offset >= size_ || ref.size > size_ - ref.offset - kHeader)
    return false;
  unsigned char* at = base_ + ref.offset;
  if (seqAt(at).load(std::memory_order_acquire) != ref.seq) return false;
  std::uint64_t size = 0;
  std::memcpy(&size, at + 8, sizeof size);
  if (size != ref.size) return false;
  std::memcpy(dst, at + kHeader, ref.size);
  std::atomic_thread_fence(std::memory_order_acquire);
  return seqAt(at).load(std::memory_order_acquire) == ref.seq;  // not overwritten while it was copied
}

}  // namespace inet::remote
