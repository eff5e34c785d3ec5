#include "PlyCheck.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <vector>

#include "CloudText.h"
#include "logicnet/Error.h"

namespace inet::cloud {

namespace {

constexpr std::uint64_t kMaxRecords = std::uint64_t{1} << 31;

struct Scalar {
  int size = 4;
  bool integer = false;
  bool isSigned = true;
};

struct Property {
  std::string name;
  Scalar type;
  bool list = false;
  Scalar countType;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> props;
};

// The types PCL's PLY parser knows, by both of their names.
bool scalarType(const std::string& n, Scalar& s) {
  static const struct {
    const char* name;
    Scalar type;
  } kTypes[] = {{"char", {1, true, true}},     {"int8", {1, true, true}},     {"uchar", {1, true, false}},
                {"uint8", {1, true, false}},   {"short", {2, true, true}},    {"int16", {2, true, true}},
                {"ushort", {2, true, false}},  {"uint16", {2, true, false}},  {"int", {4, true, true}},
                {"int32", {4, true, true}},    {"uint", {4, true, false}},    {"uint32", {4, true, false}},
                {"float", {4, false, true}},   {"float32", {4, false, true}}, {"double", {8, false, true}},
                {"float64", {8, false, true}}};
  for (const auto& t : kTypes)
    if (n == t.name) {
      s = t.type;
      return true;
    }
  return false;
}

bool isUchar(const Property& p) { return !p.list && p.type.integer && !p.type.isSigned && p.type.size == 1; }

bool isIntegerText(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

class PlyChecker {
 public:
  explicit PlyChecker(std::string file) : file_(std::move(file)) {}

  void run() {
    std::ifstream in(file_, std::ios::binary);
    if (!in) throw Error(file_ + ": cannot open the file (does it exist?)");
    readHeader(in);
    checkHeader();
    for (const auto& e : elements_) {
      if (format_ == "ascii")
        checkAsciiElement(in, e);
      else
        checkBinaryElement(in, e);
    }
  }

 private:
  Error fail(const std::string& what) const { return Error(file_ + " line " + std::to_string(line_) + ": " + what); }

  bool next(std::ifstream& in, std::string& line) {
    if (!std::getline(in, line)) return false;
    ++line_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }

  void readHeader(std::ifstream& in) {
    std::string line;
    if (!next(in, line) || line != "ply") {
      line_ = 1;
      throw fail("a PLY file starts with the line 'ply'");
    }
    for (;;) {
      if (!next(in, line)) throw fail("the header ends before 'end_header'");
      auto t = splitWords(line);
      if (t.empty() || t[0] == "comment") continue;
      if (t[0] == "end_header") break;
      if (t[0] == "format") {
        if (t.size() != 3) throw fail("'format' needs ascii, binary_little_endian or binary_big_endian and 1.0");
        if (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian")
          throw fail("format '" + t[1] + "' is not ascii, binary_little_endian or binary_big_endian");
        if (t[2] != "1.0") throw fail("format version '" + t[2] + "' is not 1.0");
        format_ = t[1];
      } else if (t[0] == "obj_info") {
        readObjInfo(t);
      } else if (t[0] == "element") {
        std::uint64_t n = 0;
        if (t.size() != 3 || !parseCount(t[2], kMaxRecords, n))
          throw fail("'element' needs a name and a count from 0 to " + std::to_string(kMaxRecords));
        for (const auto& e : elements_)
          if (e.name == t[1]) throw fail("element '" + t[1] + "' is declared twice");
        elements_.push_back({t[1], n, {}});
      } else if (t[0] == "property") {
        readProperty(t);
      } else {
        throw fail("unknown header line '" + t[0] + "'");
      }
    }
    if (format_.empty()) throw fail("the header has no 'format' line");
  }

  void readObjInfo(const std::vector<std::string>& t) {
    // PCL sizes an organized cloud from these two before it reads a vertex.
    if (t.size() < 3 || (t[1] != "num_cols" && t[1] != "num_rows")) return;
    std::uint64_t v = 0;
    if (!parseCount(t[2], kMaxRecords, v)) throw fail("obj_info " + t[1] + " '" + t[2] + "' is not a count");
    (t[1] == "num_cols" ? cols_ : rows_) = v;
  }

  void readProperty(const std::vector<std::string>& t) {
    if (elements_.empty()) throw fail("'property' before any 'element'");
    Property p;
    if (t.size() == 5 && t[1] == "list") {
      p.list = true;
      if (!scalarType(t[2], p.countType) || !p.countType.integer) throw fail("unknown list count type '" + t[2] + "'");
      if (!scalarType(t[3], p.type)) throw fail("unknown property type '" + t[3] + "'");
      p.name = t[4];
    } else if (t.size() == 3) {
      if (!scalarType(t[1], p.type)) throw fail("unknown property type '" + t[1] + "'");
      p.name = t[2];
    } else {
      throw fail("'property' needs a type and a name");
    }
    for (const auto& q : elements_.back().props)
      if (q.name == p.name) throw fail("property '" + p.name + "' is declared twice");
    elements_.back().props.push_back(p);
  }

  void checkHeader() {
    const Element* vertex = nullptr;
    const Element* grid = nullptr;
    for (const auto& e : elements_) {
      if (e.name == "vertex") vertex = &e;
      if (e.name == "range_grid") grid = &e;
    }
    if (!vertex) throw Error(file_ + ": the PLY file has no 'vertex' element");
    for (const char* axis : {"x", "y", "z"}) {
      auto it = std::find_if(vertex->props.begin(), vertex->props.end(),
                             [&](const Property& p) { return p.name == axis && !p.list; });
      if (it == vertex->props.end()) throw Error(file_ + ": the vertex element has no property " + axis);
    }
    checkColours(*vertex);
    const std::uint64_t points = std::max(vertex->count, grid ? grid->count : 0);
    if ((cols_ || rows_) && cols_ * rows_ > points)
      throw Error(file_ + ": obj_info num_cols " + std::to_string(cols_) + " x num_rows " + std::to_string(rows_) +
                  " is more than the " + std::to_string(points) + " points of the file");
  }

  // PCL packs uchar red, green and blue into one rgb value as it reads them, writing it when
  // it reaches blue at the place it noted at red: they must come in this order, together.
  void checkColours(const Element& vertex) const {
    static const char* kNames[2][3] = {{"red", "green", "blue"}, {"diffuse_red", "diffuse_green", "diffuse_blue"}};
    for (const auto& names : kNames) {
      auto at = [&](const char* n) {
        for (std::size_t k = 0; k < vertex.props.size(); ++k)
          if (vertex.props[k].name == n && isUchar(vertex.props[k])) return static_cast<long>(k);
        return -1L;
      };
      long r = at(names[0]), g = at(names[1]), b = at(names[2]);
      if (r < 0 && g < 0 && b < 0) continue;
      if (r < 0 || g != r + 1 || b != r + 2)
        throw Error(file_ + ": the uchar colour properties of the vertex element must be " + names[0] + " " +
                    names[1] + " " + names[2] + ", one after the other");
    }
  }

  void checkAsciiElement(std::ifstream& in, const Element& e) {
    std::string line;
    std::vector<std::uint64_t> listLengths;
    for (std::uint64_t i = 0; i < e.count; ++i) {
      if (!next(in, line))
        throw Error(file_ + ": the data ends in element '" + e.name + "' " + std::to_string(i) + " of " +
                    std::to_string(e.count) + " (line " + std::to_string(line_ + 1) + ")");
      auto t = splitWords(line);
      if (t.empty()) throw fail("an empty line where element '" + e.name + "' " + std::to_string(i) + " should be");
      std::size_t pos = 0;
      std::size_t list = 0;
      for (const auto& p : e.props) {
        if (pos >= t.size()) throw fail("too few values for element '" + e.name + "'");
        if (p.list) {
          std::uint64_t n = 0;
          if (!parseCount(t[pos], UINT32_MAX, n))
            throw fail("'" + t[pos] + "' as the length of list '" + p.name + "' is not a count");
          ++pos;
          if (n > t.size() - pos) throw fail("the list '" + p.name + "' is longer than the line");
          for (std::uint64_t j = 0; j < n; ++j, ++pos) checkValue(t[pos], p);
          checkListLength(e, p, list++, n, listLengths);
        } else {
          checkValue(t[pos++], p);
        }
      }
      if (pos != t.size())
        throw fail("expected " + std::to_string(pos) + " values for element '" + e.name + "', got " +
                   std::to_string(t.size()));
    }
  }

  void checkValue(const std::string& s, const Property& p) const {
    bool ok = p.type.integer ? isIntegerText(s) : isNumber(s);
    if (!ok) throw fail("'" + s + "' in property '" + p.name + "' is not " + (p.type.integer ? "an integer" : "a number"));
  }

  // PCL learns the length of a vertex's list from the first vertex and keeps it for all.
  void checkListLength(const Element& e, const Property& p, std::size_t list, std::uint64_t n,
                       std::vector<std::uint64_t>& lengths) const {
    if (e.name != "vertex") return;
    if (lengths.size() <= list) {
      lengths.push_back(n);
    } else if (lengths[list] != n) {
      throw Error(file_ + ": the list '" + p.name + "' of the vertices has " + std::to_string(lengths[list]) +
                  " values in the first vertex and " + std::to_string(n) + " in another; PCL needs one length");
    }
  }

  // Walks the records by their sizes (reading only list lengths) and never past the file's end.
  void checkBinaryElement(std::ifstream& in, const Element& e) {
    if (dataEnd_ == 0) {
      dataPos_ = static_cast<std::uint64_t>(in.tellg());
      in.seekg(0, std::ios::end);
      dataEnd_ = static_cast<std::uint64_t>(in.tellg());
    }
    auto cut = [&](std::uint64_t i) {
      return Error(file_ + ": the binary data ends in element '" + e.name + "' " + std::to_string(i) + " of " +
                   std::to_string(e.count));
    };
    const std::uint64_t room = dataEnd_ - std::min(dataPos_, dataEnd_);
    bool lists = std::any_of(e.props.begin(), e.props.end(), [](const Property& p) { return p.list; });
    if (!lists) {
      std::uint64_t record = 0;
      for (const auto& p : e.props) record += static_cast<std::uint64_t>(p.type.size);
      if (record && room / record < e.count) throw cut(room / record);
      dataPos_ += record * e.count;
      return;
    }
    const bool big = format_ == "binary_big_endian";
    std::vector<std::uint64_t> listLengths;
    for (std::uint64_t i = 0; i < e.count; ++i) {
      std::size_t list = 0;
      for (const auto& p : e.props) {
        if (!p.list) {
          dataPos_ += static_cast<std::uint64_t>(p.type.size);
          continue;
        }
        const auto size = static_cast<std::uint64_t>(p.countType.size);
        if (dataPos_ + size > dataEnd_) throw cut(i);
        unsigned char b[4] = {0, 0, 0, 0};
        in.seekg(static_cast<std::streamoff>(dataPos_));
        if (!in.read(reinterpret_cast<char*>(b), static_cast<std::streamsize>(size))) throw cut(i);
        dataPos_ += size;
        std::uint64_t n = 0;
        for (std::uint64_t k = 0; k < size; ++k) n = (n << 8) | b[big ? k : size - 1 - k];
        if (p.countType.isSigned && (b[big ? 0 : size - 1] & 0x80))
          throw Error(file_ + ": the list '" + p.name + "' of element '" + e.name + "' " + std::to_string(i) +
                      " has a negative length");
        dataPos_ += n * static_cast<std::uint64_t>(p.type.size);
        checkListLength(e, p, list++, n, listLengths);
      }
      if (dataPos_ > dataEnd_) throw cut(i);
    }
  }

  std::string file_;
  int line_ = 0;
  std::string format_;
  std::vector<Element> elements_;
  std::uint64_t cols_ = 0, rows_ = 0;
  std::uint64_t dataPos_ = 0, dataEnd_ = 0;  // binary data: where the next record starts, the file's end
};

}  // namespace

void checkPlyFile(const std::string& path) { PlyChecker(path).run(); }

}  // namespace inet::cloud
