#include "RosBag.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <rosbag/bag.h>
#include <rosbag/query.h>
#include <rosbag/view.h>

#include "Convert.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <tuple>
#include <type_traits>

namespace inet::ros1 {

namespace {

// A header stamp of 0 is ROS's "no stamp"; a value stamped exactly 0 ns (the first frame of a
// video file) is written with this connection-header field, so that it comes back stamped.
const char* const kStampField = "inet_stamp";

/// The connection header's word for a stamp of exactly 0 ns (see kStampField).
bool stampedZero(const rosbag::MessageInstance& m) {
  auto ch = m.getConnectionHeader();
  return ch && ch->count(kStampField);
}

}  // namespace

// ---- Writer ---------------------------------------------------------------------------------

struct Writer::Impl {
  rosbag::Bag bag;
  bool closeChunk = false;

  template <class M>
  void put(const Message& src, const M& msg) {
    auto h = boost::make_shared<ros::M_string>();
    (*h)["type"] = ros::message_traits::datatype<M>();
    (*h)["md5sum"] = ros::message_traits::md5sum<M>();
    (*h)["message_definition"] = ros::message_traits::definition<M>();
    (*h)["callerid"] = "/imagenets";
    (*h)["latching"] = "0";
    if (src.stamp.stamped && src.stamp.ns == 0) (*h)[kStampField] = "zero";
    if (closeChunk) bag.setChunkThreshold(0);  // this message closes the chunk
    bag.write(src.topic, rosTime(std::max<std::int64_t>(src.timeNs, 1)), msg, h);
    if (closeChunk) {
      bag.setChunkThreshold(768 * 1024);
      closeChunk = false;
    }
  }
};

Writer::Writer(const std::string& path, Compression c) : d_(std::make_unique<Impl>()) {
  d_->bag.open(path, rosbag::bagmode::Write);
  d_->bag.setCompression(c == Compression::LZ4   ? rosbag::compression::LZ4
                         : c == Compression::BZ2 ? rosbag::compression::BZ2
                                                 : rosbag::compression::Uncompressed);
}

Writer::~Writer() {
  try {
    close();
  } catch (const std::exception&) {  // a full or vanished disk: nothing more can be done here
  }
}

void Writer::close() {
  if (d_->bag.isOpen()) d_->bag.close();
}

void Writer::closeChunkAfterNext() { d_->closeChunk = true; }

void Writer::write(const Message& m) {
  // (Images, as ImageValue: their pixels go into the bag with no message in between.)
  withType(m.kind, [&](auto* type) {
    std::remove_pointer_t<decltype(type)> msg;
    encode(m, msg);
    d_->put(m, msg);
  });
}

// ---- Reader ---------------------------------------------------------------------------------

namespace {

// rosbag's reader trusts the lengths a file gives: a record that says it holds 2 GiB makes it
// allocate them before it finds the file shorter. The records of the file's top level (chunks,
// connections, the index) are walked first, and a file whose lengths do not add up, whose index
// or chunk positions start no record, or whose chunk would unpack to more than 1 GiB is
// refused, saying where. (Version 2.0, the only one rosbag writes; other files are left to
// rosbag, which says what they are.)
void checkStructure(const std::string& path) {
  constexpr std::uint64_t kMaxChunk = 1ull << 30;
  // Read with pread, a few bytes per record: the walk costs some microseconds per message.
  struct File {
    int fd = -1;
    ~File() {
      if (fd >= 0) ::close(fd);
    }
  } file;
  file.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat st {};
  if (file.fd < 0 || ::fstat(file.fd, &st) != 0 || !S_ISREG(st.st_mode)) return;  // (rosbag says what it is)
  const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
  // A file checked already, unchanged since (a replay that starts over, a loop): not again.
  using Version = std::tuple<dev_t, ino_t, std::uint64_t, std::int64_t, std::int64_t>;
  const Version version{st.st_dev, st.st_ino, size, static_cast<std::int64_t>(st.st_mtim.tv_sec),
                        static_cast<std::int64_t>(st.st_mtim.tv_nsec)};
  static std::mutex checkedMutex;
  static std::map<std::string, Version> checked;
  {
    std::lock_guard<std::mutex> lock(checkedMutex);
    auto it = checked.find(path);
    if (it != checked.end() && it->second == version) return;
  }
  auto readAt = [&](std::uint64_t pos, void* to, std::size_t n) {
    for (std::size_t done = 0; done < n;) {
      const ssize_t got = ::pread(file.fd, static_cast<char*>(to) + done, n - done, static_cast<off_t>(pos + done));
      if (got <= 0) {
        if (got < 0 && errno == EINTR) continue;
        throw std::runtime_error("the bag cannot be read at byte " + std::to_string(pos + done));
      }
      done += static_cast<std::size_t>(got);
    }
  };
  // The version line as rosbag reads it ("#ROS%*s V%d.%d": "#ROSBAG V2.0", then a newline).
  char start[4096];
  const std::size_t startBytes = static_cast<std::size_t>(std::min<std::uint64_t>(size, sizeof start));
  readAt(0, start, startBytes);
  const char* newline = static_cast<const char*>(std::memchr(start, '\n', startBytes));
  if (!newline) return;  // (rosbag: not a bag)
  const std::string line(start, static_cast<std::size_t>(newline - start));
  int major = 0, minor = 0;
  if (std::sscanf(line.c_str(), "#ROS%*s V%d.%d", &major, &minor) != 2) return;
  if (major != 2 || minor != 0)
    throw std::runtime_error("it is a bag of version " + std::to_string(major) + "." + std::to_string(minor) +
                             ", and only version 2.0 is read");
  const std::uint64_t first = line.size() + 1;
  auto damaged = [](std::uint64_t at, const std::string& what) {
    return std::runtime_error("the bag is damaged: the record at byte " + std::to_string(at) + " " + what);
  };
  auto le32 = [](const void* at) {
    const auto* b = static_cast<const unsigned char*>(at);
    return std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24;
  };
  auto u32 = [&](std::uint64_t pos) {
    unsigned char b[4];
    readAt(pos, b, 4);
    return le32(b);
  };
  // The fields of a record's header: (length, "name=value") each.
  auto field = [](const std::string& h, const std::string& name, std::string& value) {
    for (std::size_t p = 0; p + 4 <= h.size();) {
      std::uint32_t n = 0;
      std::memcpy(&n, h.data() + p, 4);  // (little-endian: x86 and ARM as the bag)
      if (n > h.size() - p - 4) return false;
      const std::size_t eq = h.find('=', p + 4);
      if (eq != std::string::npos && eq < p + 4 + n && h.compare(p + 4, eq - p - 4, name) == 0) {
        value = h.substr(eq + 1, p + 4 + n - eq - 1);
        return true;
      }
      p += 4 + n;
    }
    return false;
  };
  auto number = [](const std::string& v) {
    std::uint64_t x = 0;
    for (std::size_t i = 0; i < v.size() && i < 8; ++i) x |= std::uint64_t{static_cast<unsigned char>(v[i])} << (8 * i);
    return x;
  };
  // Every field of a header is (length, "name=value"), and they fill it exactly: ROS's own
  // header parser reads past a field that says it is longer.
  auto checkHeader = [&](const std::string& h, std::uint64_t at) {
    for (std::size_t p = 0; p < h.size();) {
      std::uint32_t n = 0;
      if (h.size() - p < 4) throw damaged(at, "has a header that ends in the middle of a field");
      std::memcpy(&n, h.data() + p, 4);
      if (n > h.size() - p - 4) throw damaged(at, "has a header field of " + std::to_string(n) + " bytes, longer than the header");
      if (std::memchr(h.data() + p + 4, '=', n) == nullptr) throw damaged(at, "has a header field without '='");
      p += 4 + std::size_t{n};
    }
  };
  std::set<std::uint64_t> records, chunks;
  std::vector<std::uint64_t> wanted, wantedChunks;  // positions other records name
  std::string header;
  // The records of the last uncompressed chunk, by their offset in it: the index data records
  // after a chunk give the offsets of its messages, and rosbag reads a record at each.
  std::set<std::uint64_t> inChunk;
  bool plainChunk = false;
  // The records in [from, to): the file's top level, or the records inside a chunk that is not
  // compressed (those of a compressed chunk are rosbag's to read).
  std::function<void(std::uint64_t, std::uint64_t, bool)> walk = [&](std::uint64_t from, std::uint64_t to, bool top) {
    for (std::uint64_t at = from; at < to;) {
      if (to - at < 8) throw damaged(at, "is cut off");
      const std::uint32_t headerLength = u32(at);
      if (headerLength > to - at - 8)
        throw damaged(at, "has a header of " + std::to_string(headerLength) + " bytes, more than " +
                              (top ? "the file holds" : "its chunk holds"));
      header.resize(headerLength + 4);  // the header, then the data's length
      readAt(at + 4, header.data(), header.size());
      const std::uint32_t dataLength = le32(header.data() + headerLength);
      header.resize(headerLength);
      checkHeader(header, at);
      if (dataLength > to - at - 8 - headerLength)
        throw damaged(at, "has " + std::to_string(dataLength) + " bytes of data, more than " +
                              (top ? "the file holds" : "its chunk holds"));
      const std::uint64_t data = at + 8 + headerLength;
      std::string op, v;
      // A connection record's data is a header too (the connection's), read by the same parser.
      if (field(header, "op", op) && op.size() == 1 && op[0] == 0x07) {
        std::string connection(dataLength, '\0');
        readAt(data, connection.data(), connection.size());
        checkHeader(connection, at);
      }
      if (!top) inChunk.insert(at - from);
      if (top && field(header, "op", op) && op.size() == 1) {
        if (op[0] == 0x03 && field(header, "index_pos", v) && number(v) != 0) wanted.push_back(number(v));
        if (op[0] == 0x06 && field(header, "chunk_pos", v)) wantedChunks.push_back(number(v));
        if (op[0] == 0x05) {
          std::string compression;
          const std::uint64_t unpacked = field(header, "size", v) ? number(v) : 0;
          if (unpacked > kMaxChunk) throw damaged(at, "is a chunk of " + std::to_string(unpacked) + " bytes (at most 1 GiB)");
          const bool plain = field(header, "compression", compression) && compression == "none";
          if (plain && unpacked != dataLength)
            throw damaged(at, "is a chunk of " + std::to_string(unpacked) + " bytes with " + std::to_string(dataLength) + " bytes of data");
          chunks.insert(at);
          inChunk.clear();
          plainChunk = plain;
          if (plain) walk(data, data + dataLength, false);
        }
        if (op[0] == 0x04) {  // index data: (sec, nsec, offset) per message of the chunk before
          if (dataLength % 12 != 0) throw damaged(at, "is an index of " + std::to_string(dataLength) + " bytes, not 12 per message");
          std::string entries(plainChunk ? dataLength : 0, '\0');
          if (plainChunk) readAt(data, entries.data(), entries.size());
          for (std::size_t e = 0; e < entries.size(); e += 12) {
            const std::uint32_t offset = le32(entries.data() + e + 8);
            if (!inChunk.count(offset))
              throw damaged(at, "is an index that names a message at byte " + std::to_string(offset) +
                                    " of its chunk, where no record starts");
          }
        }
      }
      if (top) records.insert(at);
      at = data + dataLength;
    }
  };
  walk(first, size, true);
  for (std::uint64_t p : wanted)
    if (!records.count(p)) throw std::runtime_error("the bag is damaged: its index is at byte " + std::to_string(p) + ", where no record starts");
  for (std::uint64_t p : wantedChunks)
    if (!chunks.count(p)) throw std::runtime_error("the bag is damaged: its index names a chunk at byte " + std::to_string(p) + ", where none starts");
  std::lock_guard<std::mutex> lock(checkedMutex);
  if (checked.size() > 256) checked.clear();
  checked[path] = version;
}

}  // namespace

namespace {

// The message as T; rosbag gives null when the connection's type or checksum is not T's (a
// damaged or hostile file), which is refused here, not dereferenced.
template <class T>
boost::shared_ptr<T> instantiated(const rosbag::MessageInstance& mi) {
  boost::shared_ptr<T> p = mi.instantiate<T>();
  if (!p)
    throw std::runtime_error("the message at " + std::to_string(nanoseconds(mi.getTime())) + " ns on '" + mi.getTopic() +
                             "' is not the " + mi.getDataType() + " its connection says");
  return p;
}

}  // namespace

struct Reader::Impl {
  rosbag::Bag bag;
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator it, end;
  std::int64_t first = 0;
};

Reader::Reader(const std::string& path) : d_(std::make_unique<Impl>()) {
  checkStructure(path);
  d_->bag.open(path, rosbag::bagmode::Read);
}
Reader::~Reader() = default;

std::vector<std::pair<std::string, std::string>> Reader::topics() const {
  std::map<std::string, std::string> t;
  rosbag::View all(d_->bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) t[c->topic] = c->datatype;
  return {t.begin(), t.end()};
}

bool Reader::start(const std::vector<std::string>& topics, std::int64_t startNs) {
  d_->view = std::make_unique<rosbag::View>(d_->bag, rosbag::TopicQuery(topics));
  if (d_->view->size() == 0) return false;
  d_->first = nanoseconds(d_->view->getBeginTime());
  if (startNs > 0)  // a second view, from the start time on
    d_->view = std::make_unique<rosbag::View>(d_->bag, rosbag::TopicQuery(topics), rosTime(d_->first + startNs));
  d_->it = d_->view->begin();
  d_->end = d_->view->end();
  return d_->it != d_->end;
}

std::int64_t Reader::firstNs() const { return d_->first; }
bool Reader::atEnd() const { return !d_->view || d_->it == d_->end; }
std::int64_t Reader::nextTimeNs() const { return nanoseconds(d_->it->getTime()); }
const std::string& Reader::nextTopic() const { return d_->it->getTopic(); }

Message Reader::next(cv::Mat* reuse) {
  const rosbag::MessageInstance mi = *d_->it;  // a copy: the iterator moves on below
  Message m;
  m.topic = mi.getTopic();
  m.datatype = mi.getDataType();
  m.timeNs = nanoseconds(mi.getTime());
  ++d_->it;
  if (!kindOf(m.datatype, m.kind)) throw std::runtime_error("messages of type '" + m.datatype + "' are not supported");
  // Images (ImageValue) are read from the bag's buffer straight into the frame lent.
  ImageLoan loan(m.kind == Kind::Image ? reuse : nullptr);
  withType(m.kind, [&](auto* type) { decode(*instantiated<std::remove_pointer_t<decltype(type)>>(mi), m); });
  if (hasHeader(m.kind) && !m.stamp.stamped && stampedZero(mi)) m.stamp.stamped = true;
  return m;
}

}  // namespace inet::ros1
