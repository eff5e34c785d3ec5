// PCD and PLY files, read and written without libpcl_io (which would load VTK into every
// process that loads plug-ins). Used by the point cloud plug-in's LoadCloud and SaveCloud and
// by inet-run --save. Written: PCD v0.7 with fields x y z rgb (TYPE F F F U), PLY with float
// x y z and uchar red green blue; each in binary or ascii.

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "logicnet/CloudFiles.h"
#include "logicnet/Error.h"

namespace inet {

namespace {

static_assert(std::endian::native == std::endian::little, "the binary readers assume a little-endian host");

std::string lowerExt(const std::string& path) {
  auto dot = path.find_last_of('.');
  auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string e = path.substr(dot);
  for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> t;
  std::istringstream s(line);
  std::string w;
  while (s >> w) t.push_back(w);
  return t;
}

bool parseDouble(const std::string& s, double& v) {
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec == std::errc() && p == e) return true;
  // from_chars accepts "nan" and "inf"; also take "-nan" and the spelling "NaN".
  std::string l = s;
  for (auto& c : l) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (l == "nan" || l == "-nan" || l == "+nan") {
    v = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  return false;
}

bool isIntegerText(const std::string& s) {
  if (s.empty()) return false;
  std::size_t i = (s[0] == '-' || s[0] == '+') ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

// One scalar of a binary record, as double. `type` is the PCD letter (F, U, I) with `size`
// bytes, or a PLY type name mapped to the same.
double readScalar(const char* p, char type, int size) {
  switch (type) {
    case 'F':
      if (size == 4) return std::bit_cast<float>(*reinterpret_cast<const std::uint32_t*>(p));
      return *reinterpret_cast<const double*>(p);
    case 'U':
      if (size == 1) return static_cast<unsigned char>(*p);
      if (size == 2) { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
      if (size == 4) { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
      { std::uint64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
    default:
      if (size == 1) return static_cast<signed char>(*p);
      if (size == 2) { std::int16_t v; std::memcpy(&v, p, 2); return v; }
      if (size == 4) { std::int32_t v; std::memcpy(&v, p, 4); return v; }
      { std::int64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
  }
}

std::uint8_t toByte(double v) {
  if (!(v > 0)) return 0;
  if (v >= 255) return 255;
  return static_cast<std::uint8_t>(std::lround(v));
}

void setColour(pcl::PointXYZRGB& p, std::uint32_t rgb) {
  p.r = static_cast<std::uint8_t>((rgb >> 16) & 0xff);
  p.g = static_cast<std::uint8_t>((rgb >> 8) & 0xff);
  p.b = static_cast<std::uint8_t>(rgb & 0xff);
  p.a = 255;
}

void finish(PointCloud& c) {
  c.is_dense = allFinite(c);
}

// ---- PCD ----------------------------------------------------------------------------------

struct PcdField {
  std::string name;
  int size = 4;
  char type = 'F';
  int count = 1;
  int offset = 0;  // bytes into a binary record
  int column = 0;  // first token in an ascii line
};

PointCloud readPcd(std::istream& in, const std::string& file) {
  std::vector<PcdField> fields;
  std::size_t width = 0, height = 1, points = 0;
  bool havePoints = false, haveWidth = false;
  std::string data;
  std::string line;
  int lineNo = 0;
  auto fail = [&](const std::string& what) -> Error {
    return Error(file + " line " + std::to_string(lineNo) + ": " + what);
  };
  auto parseCount = [&](const std::string& key, const std::vector<std::string>& t) {
    if (t.size() != 2 || !isIntegerText(t[1]) || t[1][0] == '-')
      throw fail(key + " needs one non-negative integer");
    return static_cast<std::size_t>(std::stoull(t[1]));
  };
  while (data.empty()) {
    if (!std::getline(in, line)) {
      ++lineNo;
      throw fail("the header ends before its DATA line");
    }
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    auto t = split(line);
    if (t.empty() || t[0][0] == '#') continue;
    const std::string& key = t[0];
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS" || key == "COLUMNS") {
      fields.clear();
      for (std::size_t i = 1; i < t.size(); ++i) fields.push_back({t[i]});
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      if (t.size() != fields.size() + 1)
        throw fail(key + " lists " + std::to_string(t.size() - 1) + " entries for " + std::to_string(fields.size()) +
                   " FIELDS");
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const std::string& v = t[i + 1];
        if (key == "TYPE") {
          if (v != "F" && v != "U" && v != "I") throw fail("TYPE of field '" + fields[i].name + "' is '" + v + "', not F, U or I");
          fields[i].type = v[0];
        } else {
          if (!isIntegerText(v) || std::stoi(v) <= 0) throw fail(key + " of field '" + fields[i].name + "' is '" + v + "'");
          int n = std::stoi(v);
          if (key == "SIZE") {
            if (n != 1 && n != 2 && n != 4 && n != 8) throw fail("SIZE of field '" + fields[i].name + "' is " + v + ", not 1, 2, 4 or 8");
            fields[i].size = n;
          } else {
            fields[i].count = n;
          }
        }
      }
    } else if (key == "WIDTH") {
      width = parseCount(key, t);
      haveWidth = true;
    } else if (key == "HEIGHT") {
      height = parseCount(key, t);
    } else if (key == "POINTS") {
      points = parseCount(key, t);
      havePoints = true;
    } else if (key == "DATA") {
      if (t.size() != 2) throw fail("DATA needs ascii or binary");
      data = t[1];
      if (data == "binary_compressed") throw fail("DATA binary_compressed is not supported: save the file as binary or ascii");
      if (data != "ascii" && data != "binary") throw fail("DATA is '" + data + "', not ascii or binary");
    } else {
      throw fail("unknown header entry '" + key + "' (is this a PCD file?)");
    }
  }
  if (fields.empty()) throw fail("the header has no FIELDS");
  for (const auto& f : fields)
    if (f.type == 'F' && f.size != 4 && f.size != 8)
      throw fail("field '" + f.name + "' is TYPE F with SIZE " + std::to_string(f.size) + ": floats have SIZE 4 or 8");
  if (!havePoints) {
    if (!haveWidth) throw fail("the header has neither POINTS nor WIDTH");
    points = width * height;
  }
  if (!haveWidth) width = points, height = 1;
  if (width * height != points) {
    width = points;
    height = 1;
  }
  if (points > (std::size_t{1} << 31)) throw fail("POINTS " + std::to_string(points) + " is too large");
  int offset = 0, column = 0;
  const PcdField *fx = nullptr, *fy = nullptr, *fz = nullptr, *frgb = nullptr;
  for (auto& f : fields) {
    f.offset = offset;
    f.column = column;
    offset += f.size * f.count;
    column += f.count;
    if (f.name == "x") fx = &f;
    if (f.name == "y") fy = &f;
    if (f.name == "z") fz = &f;
    if ((f.name == "rgb" || f.name == "rgba") && f.size == 4) frgb = &f;
  }
  if (!fx || !fy || !fz) throw Error(file + ": the PCD file has no field " + std::string(!fx ? "x" : !fy ? "y" : "z"));
  for (const PcdField* f : {fx, fy, fz})
    if (f->type != 'F') throw Error(file + ": field '" + f->name + "' is not a floating-point field (TYPE F)");

  PointCloud cloud;
  cloud.resize(points);
  cloud.width = static_cast<std::uint32_t>(width);
  cloud.height = static_cast<std::uint32_t>(height);
  if (data == "binary") {
    std::vector<char> rec(static_cast<std::size_t>(offset));
    for (std::size_t i = 0; i < points; ++i) {
      if (!in.read(rec.data(), offset))
        throw Error(file + ": the binary data ends after " + std::to_string(i) + " of " + std::to_string(points) + " points");
      auto& p = cloud.points[i];
      p.x = static_cast<float>(readScalar(rec.data() + fx->offset, 'F', fx->size));
      p.y = static_cast<float>(readScalar(rec.data() + fy->offset, 'F', fy->size));
      p.z = static_cast<float>(readScalar(rec.data() + fz->offset, 'F', fz->size));
      if (frgb) {
        std::uint32_t v;
        std::memcpy(&v, rec.data() + frgb->offset, 4);
        setColour(p, v);
      } else {
        setColour(p, 0xffffff);
      }
    }
  } else {
    std::size_t i = 0;
    while (i < points) {
      if (!std::getline(in, line))
        throw Error(file + ": the data ends after " + std::to_string(i) + " of " + std::to_string(points) + " points (line " +
                    std::to_string(lineNo + 1) + ")");
      ++lineNo;
      auto t = split(line);
      if (t.empty()) continue;
      if (t.size() != static_cast<std::size_t>(column))
        throw fail("expected " + std::to_string(column) + " values, got " + std::to_string(t.size()));
      auto& p = cloud.points[i];
      float* xyz[3] = {&p.x, &p.y, &p.z};
      const PcdField* f3[3] = {fx, fy, fz};
      for (int k = 0; k < 3; ++k) {
        double v = 0;
        if (!parseDouble(t[static_cast<std::size_t>(f3[k]->column)], v))
          throw fail("'" + t[static_cast<std::size_t>(f3[k]->column)] + "' in field '" + f3[k]->name + "' is not a number");
        *xyz[k] = static_cast<float>(v);
      }
      if (frgb) {
        const std::string& s = t[static_cast<std::size_t>(frgb->column)];
        double v = 0;
        if (!parseDouble(s, v)) throw fail("'" + s + "' in field '" + frgb->name + "' is not a number");
        std::uint32_t packed = 0;
        if (frgb->type == 'F' && !isIntegerText(s))
          packed = std::bit_cast<std::uint32_t>(static_cast<float>(v));  // the float holds the colour's bits
        else
          packed = static_cast<std::uint32_t>(static_cast<std::int64_t>(v));
        setColour(p, packed);
      } else {
        setColour(p, 0xffffff);
      }
      ++i;
    }
  }
  finish(cloud);
  return cloud;
}

void writePcd(std::ostream& o, const PointCloud& pc, bool binary) {
  o << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\n"
    << "COUNT 1 1 1 1\nWIDTH " << pc.width << "\nHEIGHT " << pc.height << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS "
    << pc.size() << "\nDATA " << (binary ? "binary" : "ascii") << "\n";
  if (binary) {
    for (const auto& p : pc.points) {
      float xyz[3] = {p.x, p.y, p.z};
      std::uint32_t rgb = p.rgba & 0x00ffffffu;
      o.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
      o.write(reinterpret_cast<const char*>(&rgb), sizeof rgb);
    }
  } else {
    o.precision(std::numeric_limits<float>::max_digits10);
    for (const auto& p : pc.points) o << p.x << ' ' << p.y << ' ' << p.z << ' ' << (p.rgba & 0x00ffffffu) << '\n';
  }
}

// ---- PLY ----------------------------------------------------------------------------------

struct PlyProperty {
  std::string name;
  char type = 'F';
  int size = 4;
  bool list = false;
  char countType = 'U';
  int countSize = 1;
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> props;
};

bool plyType(const std::string& n, char& type, int& size) {
  static const struct { const char* name; char type; int size; } kTypes[] = {
      {"char", 'I', 1},   {"int8", 'I', 1},    {"uchar", 'U', 1},  {"uint8", 'U', 1},   {"short", 'I', 2},
      {"int16", 'I', 2},  {"ushort", 'U', 2},  {"uint16", 'U', 2}, {"int", 'I', 4},     {"int32", 'I', 4},
      {"uint", 'U', 4},   {"uint32", 'U', 4},  {"float", 'F', 4},  {"float32", 'F', 4}, {"double", 'F', 8},
      {"float64", 'F', 8}};
  for (const auto& t : kTypes)
    if (n == t.name) {
      type = t.type;
      size = t.size;
      return true;
    }
  return false;
}

PointCloud readPly(std::istream& in, const std::string& file) {
  std::string line;
  int lineNo = 0;
  auto fail = [&](const std::string& what) -> Error {
    return Error(file + " line " + std::to_string(lineNo) + ": " + what);
  };
  auto next = [&]() -> bool {
    if (!std::getline(in, line)) return false;
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  if (!next() || line != "ply") {
    lineNo = 1;
    throw fail("a PLY file starts with the line 'ply'");
  }
  std::vector<PlyElement> elements;
  std::string format;
  for (;;) {
    if (!next()) throw fail("the header ends before 'end_header'");
    auto t = split(line);
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") break;
    if (t[0] == "format") {
      if (t.size() < 2) throw fail("'format' needs ascii or binary_little_endian");
      format = t[1];
      if (format == "binary_big_endian") throw fail("format binary_big_endian is not supported: use ascii or binary_little_endian");
      if (format != "ascii" && format != "binary_little_endian") throw fail("format '" + format + "' is not ascii or binary_little_endian");
    } else if (t[0] == "element") {
      if (t.size() != 3 || !isIntegerText(t[2]) || t[2][0] == '-') throw fail("'element' needs a name and a count");
      elements.push_back({t[1], static_cast<std::size_t>(std::stoull(t[2])), {}});
    } else if (t[0] == "property") {
      if (elements.empty()) throw fail("'property' before any 'element'");
      PlyProperty p;
      if (t.size() == 5 && t[1] == "list") {
        p.list = true;
        if (!plyType(t[2], p.countType, p.countSize) || p.countType == 'F') throw fail("unknown list count type '" + t[2] + "'");
        if (!plyType(t[3], p.type, p.size)) throw fail("unknown property type '" + t[3] + "'");
        p.name = t[4];
      } else if (t.size() == 3) {
        if (!plyType(t[1], p.type, p.size)) throw fail("unknown property type '" + t[1] + "'");
        p.name = t[2];
      } else {
        throw fail("'property' needs a type and a name");
      }
      elements.back().props.push_back(p);
    } else {
      throw fail("unknown header line '" + t[0] + "'");
    }
  }
  if (format.empty()) throw fail("the header has no 'format' line");
  const PlyElement* vertex = nullptr;
  for (const auto& e : elements)
    if (e.name == "vertex") vertex = &e;
  if (!vertex) throw Error(file + ": the PLY file has no 'vertex' element");
  int ix = -1, iy = -1, iz = -1, ir = -1, ig = -1, ib = -1;
  for (std::size_t k = 0; k < vertex->props.size(); ++k) {
    const auto& p = vertex->props[k];
    int idx = static_cast<int>(k);
    if (p.list) continue;
    if (p.name == "x") ix = idx;
    if (p.name == "y") iy = idx;
    if (p.name == "z") iz = idx;
    if (p.name == "red" || p.name == "r") ir = idx;
    if (p.name == "green" || p.name == "g") ig = idx;
    if (p.name == "blue" || p.name == "b") ib = idx;
  }
  if (ix < 0 || iy < 0 || iz < 0)
    throw Error(file + ": the vertex element has no property " + std::string(ix < 0 ? "x" : iy < 0 ? "y" : "z"));
  bool colour = ir >= 0 && ig >= 0 && ib >= 0;
  if (vertex->count > (std::size_t{1} << 31)) throw Error(file + ": " + std::to_string(vertex->count) + " vertices is too many");

  PointCloud cloud;
  cloud.resize(vertex->count);
  cloud.width = static_cast<std::uint32_t>(vertex->count);
  cloud.height = 1;
  std::vector<double> values;
  const bool binary = format == "binary_little_endian";
  for (const auto& e : elements) {
    bool isVertex = &e == vertex;
    for (std::size_t i = 0; i < e.count; ++i) {
      values.assign(e.props.size(), 0.0);
      if (binary) {
        char buf[8];
        for (std::size_t k = 0; k < e.props.size(); ++k) {
          const auto& p = e.props[k];
          auto readOne = [&](char type, int size) {
            if (!in.read(buf, size))
              throw Error(file + ": the binary data ends in element '" + e.name + "' " + std::to_string(i) + " of " +
                          std::to_string(e.count));
            return readScalar(buf, type, size);
          };
          if (p.list) {
            double n = readOne(p.countType, p.countSize);
            for (long j = 0; j < static_cast<long>(n); ++j) readOne(p.type, p.size);
          } else {
            values[k] = readOne(p.type, p.size);
          }
        }
      } else {
        std::vector<std::string> t;
        while (t.empty()) {
          if (!next())
            throw Error(file + ": the data ends in element '" + e.name + "' " + std::to_string(i) + " of " +
                        std::to_string(e.count) + " (line " + std::to_string(lineNo + 1) + ")");
          t = split(line);
        }
        std::size_t pos = 0;
        for (std::size_t k = 0; k < e.props.size(); ++k) {
          const auto& p = e.props[k];
          double v = 0;
          if (pos >= t.size()) throw fail("too few values for element '" + e.name + "'");
          if (!parseDouble(t[pos], v)) throw fail("'" + t[pos] + "' in property '" + p.name + "' is not a number");
          ++pos;
          if (p.list) {
            pos += static_cast<std::size_t>(std::max(0.0, v));
            if (pos > t.size()) throw fail("the list '" + p.name + "' is longer than the line");
          } else {
            values[k] = v;
          }
        }
        if (pos != t.size()) throw fail("expected " + std::to_string(pos) + " values, got " + std::to_string(t.size()));
      }
      if (isVertex) {
        auto& pt = cloud.points[i];
        pt.x = static_cast<float>(values[static_cast<std::size_t>(ix)]);
        pt.y = static_cast<float>(values[static_cast<std::size_t>(iy)]);
        pt.z = static_cast<float>(values[static_cast<std::size_t>(iz)]);
        if (colour) {
          auto byte = [&](int idx) {
            const auto& p = vertex->props[static_cast<std::size_t>(idx)];
            double v = values[static_cast<std::size_t>(idx)];
            return toByte(p.type == 'F' ? v * 255.0 : v);  // float colours are in [0, 1]
          };
          pt.r = byte(ir);
          pt.g = byte(ig);
          pt.b = byte(ib);
          pt.a = 255;
        } else {
          setColour(pt, 0xffffff);
        }
      }
    }
    if (isVertex) break;  // the elements after the vertices (faces) are not needed
  }
  finish(cloud);
  return cloud;
}

void writePly(std::ostream& o, const PointCloud& pc, bool binary) {
  o << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\nelement vertex " << pc.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
       "property uchar blue\nend_header\n";
  if (binary) {
    for (const auto& p : pc.points) {
      float xyz[3] = {p.x, p.y, p.z};
      unsigned char c[3] = {p.r, p.g, p.b};
      o.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
      o.write(reinterpret_cast<const char*>(c), sizeof c);
    }
  } else {
    o.precision(std::numeric_limits<float>::max_digits10);
    for (const auto& p : pc.points)
      o << p.x << ' ' << p.y << ' ' << p.z << ' ' << int(p.r) << ' ' << int(p.g) << ' ' << int(p.b) << '\n';
  }
}

}  // namespace

PointCloud readCloudFile(const std::string& path) {
  std::string ext = lowerExt(path);
  if (ext != ".pcd" && ext != ".ply") throw Error(path + ": point clouds are read from .pcd or .ply files");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the file (does it exist?)");
  return ext == ".pcd" ? readPcd(in, path) : readPly(in, path);
}

void writeCloudFile(const PointCloud& cloud, const std::string& path, bool binary) {
  std::string ext = lowerExt(path);
  if (ext != ".pcd" && ext != ".ply") throw Error(path + ": point clouds are written as .pcd or .ply files");
  std::ofstream o(path, std::ios::binary);
  if (!o) throw Error(path + ": cannot open the file for writing");
  if (ext == ".pcd")
    writePcd(o, cloud, binary);
  else
    writePly(o, cloud, binary);
  o.flush();
  if (!o) throw Error(path + ": cannot write the file");
}

}  // namespace inet
