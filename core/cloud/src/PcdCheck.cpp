#include "PcdCheck.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include "CloudText.h"
#include "logicnet/Error.h"

namespace inet::cloud {

namespace {

// Bounds that no real cloud reaches and that keep every size below in 64 bits.
constexpr std::uint64_t kMaxPoints = std::uint64_t{1} << 31;
constexpr std::uint64_t kMaxCount = std::uint64_t{1} << 20;
constexpr std::uint64_t kMaxPointBytes = std::uint64_t{1} << 24;
// LZF encodes at most 264 bytes in a 3-byte back reference: no stream unpacks to more than
// 88 times its size (a little slack for the literal run at the start).
constexpr std::uint64_t kLzfMaxRatio = 89;

struct Field {
  std::string name;
  std::uint64_t size = 4;
  char type = 'F';
  std::uint64_t count = 1;
};

class PcdChecker {
 public:
  explicit PcdChecker(std::string file) : file_(std::move(file)) {}

  PcdHeader run() {
    std::ifstream in(file_, std::ios::binary);
    if (!in) throw Error(file_ + ": cannot open the file (does it exist?)");
    readHeader(in);
    checkHeader();
    std::error_code ec;
    auto fileSize = std::filesystem::file_size(file_, ec);
    if (ec) throw Error(file_ + ": cannot read the file size (" + ec.message() + ")");
    const std::uint64_t dataBytes = fileSize > dataStart_ ? fileSize - dataStart_ : 0;
    if (header_.data == "binary")
      checkBinary(dataBytes);
    else if (header_.data == "binary_compressed")
      checkCompressed(in, dataBytes);
    else
      checkAscii(in);
    return header_;
  }

 private:
  Error fail(const std::string& what) const { return Error(file_ + " line " + std::to_string(line_) + ": " + what); }

  std::uint64_t count(const std::vector<std::string>& t, std::uint64_t max) const {
    std::uint64_t v = 0;
    if (t.size() != 2 || !parseCount(t[1], max, v))
      throw fail(t[0] + " needs one integer from 0 to " + std::to_string(max));
    return v;
  }

  void readHeader(std::ifstream& in) {
    std::string line;
    while (header_.data.empty()) {
      if (!std::getline(in, line)) {
        ++line_;
        throw fail("the header ends before its DATA line");
      }
      ++line_;
      auto t = splitWords(line);
      if (t.empty() || t[0][0] == '#') continue;
      readEntry(t);
    }
    dataStart_ = static_cast<std::uint64_t>(in.tellg());
  }

  void readEntry(const std::vector<std::string>& t) {
    const std::string& key = t[0];
    if (key == "VERSION") return;
    if (key == "FIELDS" || key == "COLUMNS") {
      if (t.size() < 2) throw fail(key + " lists no field");
      fields_.clear();
      for (std::size_t i = 1; i < t.size(); ++i) fields_.push_back({t[i]});
      sized_ = typed_ = false;
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      readFieldEntry(t);
    } else if (key == "WIDTH") {
      width_ = count(t, UINT32_MAX);
      haveWidth_ = true;
    } else if (key == "HEIGHT") {
      height_ = count(t, UINT32_MAX);
      haveHeight_ = true;
    } else if (key == "POINTS") {
      // PCL allocates the points here, so the fields must be known (it refuses otherwise).
      if (fields_.empty()) throw fail("POINTS comes before FIELDS");
      header_.points = count(t, kMaxPoints);
      havePoints_ = true;
    } else if (key == "VIEWPOINT") {
      if (t.size() != 8) throw fail("VIEWPOINT needs 7 numbers (tx ty tz qw qx qy qz)");
      for (std::size_t i = 1; i < t.size(); ++i)
        if (!isNumber(t[i])) throw fail("VIEWPOINT value '" + t[i] + "' is not a number");
    } else if (key == "DATA") {
      if (t.size() != 2) throw fail("DATA needs ascii, binary or binary_compressed");
      if (t[1] != "ascii" && t[1] != "binary" && t[1] != "binary_compressed")
        throw fail("DATA is '" + t[1] + "', not ascii, binary or binary_compressed");
      header_.data = t[1];
    } else {
      throw fail("unknown header entry '" + key + "' (is this a PCD file?)");
    }
  }

  void readFieldEntry(const std::vector<std::string>& t) {
    const std::string& key = t[0];
    if (fields_.empty()) throw fail(key + " comes before FIELDS");
    if (t.size() != fields_.size() + 1)
      throw fail(key + " lists " + std::to_string(t.size() - 1) + " entries for " + std::to_string(fields_.size()) +
                 " FIELDS");
    // PCL reads TYPE with the sizes read before and COUNT with both: the order is fixed.
    if (key == "TYPE" && !sized_) throw fail("TYPE comes before SIZE (the order is FIELDS, SIZE, TYPE, COUNT)");
    if (key == "COUNT" && !typed_) throw fail("COUNT comes before TYPE (the order is FIELDS, SIZE, TYPE, COUNT)");
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      const std::string& v = t[i + 1];
      Field& f = fields_[i];
      if (key == "TYPE") {
        if (v != "F" && v != "U" && v != "I") throw fail("TYPE of field '" + f.name + "' is '" + v + "', not F, U or I");
        f.type = v[0];
        if (f.type == 'F' && f.size != 4 && f.size != 8)
          throw fail("field '" + f.name + "' is TYPE F with SIZE " + std::to_string(f.size) +
                     ": floats have SIZE 4 or 8");
      } else if (key == "SIZE") {
        std::uint64_t n = 0;
        if (!parseCount(v, 8, n) || (n != 1 && n != 2 && n != 4 && n != 8))
          throw fail("SIZE of field '" + f.name + "' is '" + v + "', not 1, 2, 4 or 8");
        f.size = n;
      } else {
        std::uint64_t n = 0;
        if (!parseCount(v, kMaxCount, n) || n == 0)
          throw fail("COUNT of field '" + f.name + "' is '" + v + "', not an integer from 1 to " +
                     std::to_string(kMaxCount));
        f.count = n;
      }
    }
    if (key == "SIZE") sized_ = true;
    if (key == "TYPE") typed_ = true;
  }

  void checkHeader() {
    if (fields_.empty()) throw fail("the header has no FIELDS");
    if (!havePoints_) throw fail("the header has no POINTS");
    for (const char* axis : {"x", "y", "z"}) {
      bool found = false;
      for (const auto& f : fields_) found = found || f.name == axis;
      if (!found) throw Error(file_ + ": the PCD file has no field " + axis);
    }
    pointBytes_ = 0;
    values_ = 0;
    for (const auto& f : fields_) {
      if (f.type == 'F' && f.size != 4 && f.size != 8)  // no TYPE line: PCL takes every field as F
        throw fail("field '" + f.name + "' has SIZE " + std::to_string(f.size) + " and no TYPE (F is assumed)");
      pointBytes_ += f.size * f.count;
      values_ += f.count;
    }
    if (pointBytes_ > kMaxPointBytes)
      throw fail("a point of " + std::to_string(pointBytes_) + " bytes is too large");
    // PCL's rules for old headers: no WIDTH and no HEIGHT is an unorganized cloud, and so is
    // a WIDTH without HEIGHT.
    if (!haveWidth_ && !haveHeight_) width_ = header_.points;
    if (!haveHeight_) {
      height_ = 1;
      if (width_ == 0) width_ = header_.points;
    } else if (width_ == 0 && header_.points != 0) {
      throw fail("HEIGHT " + std::to_string(height_) + " without WIDTH");
    }
    if (width_ * height_ != header_.points)
      throw fail("WIDTH " + std::to_string(width_) + " x HEIGHT " + std::to_string(height_) + " is not POINTS " +
                 std::to_string(header_.points));
  }

  void checkBinary(std::uint64_t dataBytes) const {
    const std::uint64_t need = header_.points * pointBytes_;
    if (dataBytes < need)
      throw Error(file_ + ": the binary data ends after " + std::to_string(dataBytes / pointBytes_) + " of " +
                  std::to_string(header_.points) + " points (" + std::to_string(dataBytes) + " of " +
                  std::to_string(need) + " bytes)");
  }

  void checkCompressed(std::ifstream& in, std::uint64_t dataBytes) const {
    if (header_.points == 0) return;
    std::uint32_t sizes[2] = {0, 0};
    if (dataBytes < sizeof sizes || !in.read(reinterpret_cast<char*>(sizes), sizeof sizes))
      throw Error(file_ + ": the binary_compressed data ends before its two sizes");
    const std::uint64_t packed = sizes[0], unpacked = sizes[1];
    const std::uint64_t need = header_.points * pointBytes_;
    if (packed + sizeof sizes > dataBytes)
      throw Error(file_ + ": the binary_compressed data is cut: " + std::to_string(dataBytes - sizeof sizes) + " of " +
                  std::to_string(packed) + " compressed bytes are in the file");
    if (unpacked != need)
      throw Error(file_ + ": the binary_compressed data unpacks to " + std::to_string(unpacked) + " bytes, but POINTS " +
                  std::to_string(header_.points) + " of " + std::to_string(pointBytes_) + " bytes need " +
                  std::to_string(need));
    if (unpacked > packed * kLzfMaxRatio + 64)
      throw Error(file_ + ": the binary_compressed data claims " + std::to_string(unpacked) + " bytes from " +
                  std::to_string(packed) + " compressed bytes, more than LZF can unpack");
  }

  void checkAscii(std::ifstream& in) {
    std::string line;
    std::uint64_t i = 0;
    while (i < header_.points) {
      if (!std::getline(in, line))
        throw Error(file_ + ": the data ends after " + std::to_string(i) + " of " + std::to_string(header_.points) +
                    " points (line " + std::to_string(line_ + 1) + ")");
      ++line_;
      if (line.empty()) continue;  // PCL skips empty lines; a line of blanks is a point to it
      checkAsciiLine(line);
      ++i;
    }
  }

  // One line of ascii data: as many numbers as the fields have values. Reads the words in
  // place (no copies): this runs once per point.
  void checkAsciiLine(const std::string& line) const {
    std::size_t pos = 0, k = 0;
    auto field = fields_.begin();
    std::uint64_t inField = 0;
    for (;;) {
      pos = line.find_first_not_of(" \t\r", pos);
      if (pos == std::string::npos) break;
      std::size_t end = line.find_first_of(" \t\r", pos);
      if (end == std::string::npos) end = line.size();
      if (k < values_) {
        std::string_view word(line.data() + pos, end - pos);
        if (!isNumber(word)) throw fail("'" + std::string(word) + "' in field '" + field->name + "' is not a number");
        if (++inField == field->count) ++field, inField = 0;
      }
      ++k;
      pos = end;
    }
    if (k != values_) throw fail("expected " + std::to_string(values_) + " values, got " + std::to_string(k));
  }

  std::string file_;
  int line_ = 0;
  std::vector<Field> fields_;
  bool sized_ = false, typed_ = false;
  std::uint64_t width_ = 0, height_ = 0;
  bool haveWidth_ = false, haveHeight_ = false, havePoints_ = false;
  std::uint64_t dataStart_ = 0;
  std::uint64_t pointBytes_ = 0, values_ = 0;
  PcdHeader header_;
};

}  // namespace

PcdHeader checkPcdFile(const std::string& path) { return PcdChecker(path).run(); }

}  // namespace inet::cloud
