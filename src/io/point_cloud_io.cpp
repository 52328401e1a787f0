// SPDX-License-Identifier: MIT
#include "io/point_cloud_io.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <lzf.h>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/number_text.h"
#include "core/units.h"

namespace hx::io {

namespace {

std::vector<std::size_t> finiteIndices(const PointCloud& cloud) {
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.positions[i].allFinite()) indices.push_back(i);
  }
  return indices;
}

template <typename T>
void append(std::string& bytes, T value) {
  static_assert(std::endian::native == std::endian::little,
                "the binary writers assume a little-endian machine");
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes.append(raw, sizeof(T));
}

// PCL's binary_compressed data: the fields one after another (all x, then all y ...), LZF
// compressed, after its compressed and uncompressed sizes as 32-bit words.
std::string compressedColumns(const PointCloud& cloud, const std::vector<std::size_t>& points) {
  std::string columns;
  columns.reserve(points.size() * (3 + cloud.scalars.size()) * sizeof(double));
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i : points) append(columns, mToMm(cloud.positions[i][k]));
  }
  for (const auto& [name, values] : cloud.scalars) {
    for (std::size_t i : points) append(columns, values[i]);
  }
  // LZF grows incompressible data by at most one byte in 32.
  std::string compressed(columns.size() + columns.size() / 16 + 64, '\0');
  const unsigned int size = lzf_compress(columns.data(), static_cast<unsigned int>(columns.size()),
                                         compressed.data(), static_cast<unsigned int>(compressed.size()));
  HX_ASSERT(size > 0, "LZF output fits its worst case");
  compressed.resize(size);
  std::string bytes;
  append(bytes, static_cast<std::uint32_t>(size));
  append(bytes, static_cast<std::uint32_t>(columns.size()));
  return bytes + compressed;
}

}  // namespace

CloudFormat cloudFormatOf(const std::filesystem::path& file) {
  const std::string extension = file.extension().string();
  if (extension == ".ply") return CloudFormat::kPly;
  if (extension == ".pcd") return CloudFormat::kPcd;
  if (extension == ".xyz") return CloudFormat::kXyz;
  if (extension == ".csv") return CloudFormat::kCsv;
  throwInvalidArgument("hx::io::cloudFormatOf()",
                       expectedGot("a .ply, .pcd, .xyz or .csv file", "'" + file.string() + "'"));
}

std::string cloudBytes(const PointCloud& cloud, CloudFormat format, const CloudWriteOptions& options) {
  if (options.compressed && (options.ascii || format != CloudFormat::kPcd)) {
    throwInvalidArgument("hx::io::cloudBytes()",
                         "compression is for binary PCD files only: write to a .pcd file, without --ascii");
  }
  const std::vector<std::size_t> points = finiteIndices(cloud);
  const std::string n = std::to_string(points.size());
  std::string bytes;
  const auto textRow = [&](std::size_t i, char separator) {
    const Vector3& p = cloud.positions[i];
    std::string row = fixedText(mToMm(p.x()), 6) + separator + fixedText(mToMm(p.y()), 6) + separator +
                      fixedText(mToMm(p.z()), 6);
    for (const auto& [name, values] : cloud.scalars) row += separator + generalText(values[i], 10);
    return row + "\n";
  };
  const auto binaryRow = [&](std::size_t i) {
    const Vector3& p = cloud.positions[i];
    for (int k = 0; k < 3; ++k) append(bytes, mToMm(p[k]));
    for (const auto& [name, values] : cloud.scalars) append(bytes, values[i]);
  };
  switch (format) {
    case CloudFormat::kPly:
      bytes = std::string("ply\nformat ") + (options.ascii ? "ascii" : "binary_little_endian") +
              " 1.0\ncomment " + options.comment + "\nelement vertex " + n +
              "\nproperty double x\nproperty double y\nproperty double z\n";
      for (const auto& [name, values] : cloud.scalars) bytes += "property double " + name + "\n";
      bytes += "end_header\n";
      for (std::size_t i : points) {
        if (options.ascii) {
          bytes += textRow(i, ' ');
        } else {
          binaryRow(i);
        }
      }
      break;
    case CloudFormat::kPcd: {
      std::string fields = "x y z", sizes = "8 8 8", types = "F F F", counts = "1 1 1";
      for (const auto& [name, values] : cloud.scalars) {
        fields += " " + name;
        sizes += " 8";
        types += " F";
        counts += " 1";
      }
      bytes = "# .PCD v0.7 - " + options.comment + "\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes +
              "\nTYPE " + types + "\nCOUNT " + counts + "\nWIDTH " + n +
              "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA " +
              (options.ascii        ? "ascii"
               : options.compressed ? "binary_compressed"
                                    : "binary") +
              "\n";
      if (options.compressed) {
        bytes += compressedColumns(cloud, points);
        break;
      }
      for (std::size_t i : points) {
        if (options.ascii) {
          bytes += textRow(i, ' ');
        } else {
          binaryRow(i);
        }
      }
      break;
    }
    case CloudFormat::kXyz:
      for (std::size_t i : points) {
        const Vector3& p = cloud.positions[i];
        bytes += fixedText(mToMm(p.x()), 6) + " " + fixedText(mToMm(p.y()), 6) + " " +
                 fixedText(mToMm(p.z()), 6) + "\n";
      }
      break;
    case CloudFormat::kCsv:
      bytes = "x_mm,y_mm,z_mm";
      for (const auto& [name, values] : cloud.scalars) bytes += "," + name;
      bytes += "\n";
      for (std::size_t i : points) bytes += textRow(i, ',');
      break;
  }
  return bytes;
}

void writePointCloud(const PointCloud& cloud, const std::filesystem::path& file,
                     const CloudWriteOptions& options) {
  for (const auto& [name, values] : cloud.scalars) {
    if (values.size() != cloud.size()) {
      throwInvalidArgument("hx::io::writePointCloud()", "the attribute '" + name + "' has " +
                                                            std::to_string(values.size()) + " values for " +
                                                            std::to_string(cloud.size()) + " points");
    }
  }
  if (finiteIndices(cloud).empty()) {
    throwInvalidArgument("hx::io::writePointCloud()",
                         "the cloud has no finite point; " + file.string() + " was not written");
  }
  writeFileAtomically(file, cloudBytes(cloud, cloudFormatOf(file), options));
}

namespace {

struct Property {
  std::string name;
  std::string type;  // PLY type names, or PCD's "F8"/"U1" style mapped to them
  int size = 0;
};

int sizeOf(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

double readBinary(const char* data, const std::string& type, bool swap) {
  char raw[8];
  const int size = sizeOf(type);
  std::memcpy(raw, data, static_cast<std::size_t>(size));
  if (swap) std::reverse(raw, raw + size);
  if (type == "char" || type == "int8")
    return static_cast<double>(*reinterpret_cast<const std::int8_t*>(raw));
  if (type == "uchar" || type == "uint8")
    return static_cast<double>(*reinterpret_cast<const std::uint8_t*>(raw));
  std::int16_t i16;
  std::uint16_t u16;
  std::int32_t i32;
  std::uint32_t u32;
  float f;
  double d;
  if (type == "short" || type == "int16") return std::memcpy(&i16, raw, 2), i16;
  if (type == "ushort" || type == "uint16") return std::memcpy(&u16, raw, 2), u16;
  if (type == "int" || type == "int32") return std::memcpy(&i32, raw, 4), i32;
  if (type == "uint" || type == "uint32") return std::memcpy(&u32, raw, 4), u32;
  if (type == "float" || type == "float32") return std::memcpy(&f, raw, 4), f;
  return std::memcpy(&d, raw, 8), d;
}

class Reader {
 public:
  Reader(std::filesystem::path file) : file_(std::move(file)), bytes_(readFile(file_)) {}

  [[noreturn]] void failLine(const std::string& message) const {
    throw FileError({file_, line_, {}}, message);
  }
  [[noreturn]] void failByte(std::size_t offset, const std::string& message) const {
    throw FileError({file_, {}, static_cast<std::int64_t>(offset)}, message);
  }
  // The next header line, without its newline.
  std::string line() {
    if (at_ >= bytes_.size()) failLine("the header ends before it should; expected more header lines");
    const std::size_t end = bytes_.find('\n', at_);
    std::string text = bytes_.substr(at_, end == std::string::npos ? std::string::npos : end - at_);
    at_ = end == std::string::npos ? bytes_.size() : end + 1;
    ++line_;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    return text;
  }
  static std::vector<std::string> words(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string word; in >> word;) out.push_back(word);
    return out;
  }
  long long count(const std::string& word) const {
    long long value = -1;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc() || end != word.data() + word.size() || value < 0)
      failLine("expected a count, got '" + word + "'");
    return value;
  }

  std::filesystem::path file_;
  std::string bytes_;
  std::size_t at_ = 0;
  long long line_ = 0;
};

PointCloud fromRows(Reader& reader, const std::vector<Property>& properties, long long points, bool binary,
                    bool swap, std::size_t row_size) {
  int ix = -1, iy = -1, iz = -1;
  for (std::size_t p = 0; p < properties.size(); ++p) {
    if (properties[p].name == "x") ix = static_cast<int>(p);
    if (properties[p].name == "y") iy = static_cast<int>(p);
    if (properties[p].name == "z") iz = static_cast<int>(p);
  }
  if (ix < 0 || iy < 0 || iz < 0) reader.failLine("expected vertex properties x, y and z");
  PointCloud cloud;
  // A header cannot promise more points than the file can hold.
  const std::size_t remaining = reader.bytes_.size() - reader.at_;
  const std::size_t least_per_point = binary ? row_size : 2 * properties.size();
  if (static_cast<unsigned long long>(points) > remaining / std::max<std::size_t>(1, least_per_point)) {
    reader.failLine("the header declares " + std::to_string(points) +
                    " points, but the file has room for at most " +
                    std::to_string(remaining / std::max<std::size_t>(1, least_per_point)));
  }
  cloud.positions.reserve(static_cast<std::size_t>(points));
  std::vector<double> row(properties.size());
  for (long long i = 0; i < points; ++i) {
    if (binary) {
      std::size_t offset = reader.at_;
      for (std::size_t p = 0; p < properties.size(); ++p) {
        row[p] = readBinary(reader.bytes_.data() + offset, properties[p].type, swap);
        offset += static_cast<std::size_t>(properties[p].size);
      }
      reader.at_ += row_size;
    } else {
      const std::vector<std::string> cells = Reader::words(reader.line());
      if (cells.size() < properties.size()) {
        reader.failLine(
            expectedGot(std::to_string(properties.size()) + " values for point " + std::to_string(i),
                        std::to_string(cells.size())));
      }
      for (std::size_t p = 0; p < properties.size(); ++p) {
        double value = 0.0;
        const auto [end, error] = std::from_chars(cells[p].data(), cells[p].data() + cells[p].size(), value);
        if (error != std::errc()) reader.failLine("expected a number, got '" + cells[p] + "'");
        row[p] = value;
      }
    }
    cloud.positions.emplace_back(mmToM(row[static_cast<std::size_t>(ix)]),
                                 mmToM(row[static_cast<std::size_t>(iy)]),
                                 mmToM(row[static_cast<std::size_t>(iz)]));
    for (std::size_t p = 0; p < properties.size(); ++p) {
      // PCL names padding "_": it is no attribute.
      if (static_cast<int>(p) != ix && static_cast<int>(p) != iy && static_cast<int>(p) != iz &&
          properties[p].name != "_") {
        cloud.scalars[properties[p].name].push_back(row[p]);
      }
    }
  }
  return cloud;
}

PointCloud readPly(Reader& reader) {
  if (reader.line() != "ply") reader.failLine("expected 'ply' on the first line");
  std::string format;
  long long vertices = -1;
  std::vector<Property> properties;
  bool in_vertex = false, vertex_first = true, seen_other_element = false;
  while (true) {
    const std::string text = reader.line();
    const std::vector<std::string> w = Reader::words(text);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format" && w.size() >= 2) {
      format = w[1];
    } else if (w[0] == "element" && w.size() == 3) {
      in_vertex = w[1] == "vertex";
      if (in_vertex) {
        vertices = reader.count(w[2]);
        vertex_first = !seen_other_element;
      } else {
        seen_other_element = true;
      }
    } else if (w[0] == "property" && in_vertex) {
      if (w.size() != 3 || sizeOf(w[1]) == 0)
        reader.failLine("expected 'property TYPE NAME' with a scalar type, got '" + text + "'");
      properties.push_back({w[2], w[1], sizeOf(w[1])});
    } else if (w[0] != "property") {
      reader.failLine("unexpected header line '" + text + "'");
    }
  }
  if (vertices < 0) reader.failLine("expected an 'element vertex N' line");
  if (!vertex_first) reader.failLine("the vertex element must come first");
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") {
    reader.failLine("expected format ascii, binary_little_endian or binary_big_endian, got '" + format + "'");
  }
  std::size_t row_size = 0;
  for (const Property& p : properties) row_size += static_cast<std::size_t>(p.size);
  const bool binary = format != "ascii";
  if (binary && static_cast<unsigned long long>(vertices) >
                    (reader.bytes_.size() - reader.at_) / std::max<std::size_t>(1, row_size)) {
    reader.failByte(reader.at_, "the file ends inside the vertex data: expected " + std::to_string(vertices) +
                                    " vertices of " + std::to_string(row_size) + " bytes");
  }
  return fromRows(reader, properties, vertices, binary, format == "binary_big_endian", row_size);
}

// Replaces PCL's binary_compressed data after the header with the same points as binary
// rows, so that the binary reader takes them.
void decompressColumns(Reader& reader, const std::vector<Property>& properties, std::size_t points,
                       std::size_t row_size) {
  const std::size_t start = reader.at_;
  if (reader.bytes_.size() - start < 8)
    reader.failByte(start, "expected the compressed and uncompressed sizes (two 32-bit words) after DATA");
  std::uint32_t compressed_size = 0, size = 0;
  std::memcpy(&compressed_size, reader.bytes_.data() + start, 4);
  std::memcpy(&size, reader.bytes_.data() + start + 4, 4);
  if (compressed_size > reader.bytes_.size() - start - 8) {
    reader.failByte(start, "the compressed data should be " + std::to_string(compressed_size) +
                               " bytes, but the file has " +
                               std::to_string(reader.bytes_.size() - start - 8) + " after the sizes");
  }
  if (size % row_size != 0 || points != size / row_size) {
    reader.failByte(start + 4, "the uncompressed size is " + std::to_string(size) + " bytes, but " +
                                   std::to_string(points) + " points of " + std::to_string(row_size) +
                                   " bytes each do not");
  }
  // LZF expands at most about 100-fold (a 3-byte back reference copies up to 264 bytes): a
  // larger claim is a damaged file, not a reason to allocate gigabytes.
  if (size > 128ULL * compressed_size + 64) {
    reader.failByte(start + 4, "the uncompressed size " + std::to_string(size) +
                                   " is more than LZF can make of " + std::to_string(compressed_size) +
                                   " compressed bytes");
  }
  std::string columns(size, '\0');
  const unsigned int got =
      size == 0 ? 0 : lzf_decompress(reader.bytes_.data() + start + 8, compressed_size, columns.data(), size);
  if (got != size) {
    reader.failByte(start + 8, "the LZF data does not decompress to the " + std::to_string(size) +
                                   " bytes the header declares (it is damaged or cut short)");
  }
  std::string rows(size, '\0');
  std::size_t column_start = 0, field_offset = 0;
  for (const Property& property : properties) {
    const auto field_size = static_cast<std::size_t>(property.size);
    for (std::size_t i = 0; i < points; ++i) {
      std::memcpy(rows.data() + i * row_size + field_offset, columns.data() + column_start + i * field_size,
                  field_size);
    }
    column_start += points * field_size;
    field_offset += field_size;
  }
  reader.bytes_.resize(start);
  reader.bytes_ += rows;
}

PointCloud readPcd(Reader& reader) {
  std::vector<std::string> fields, sizes, types, counts;
  long long points = -1;
  std::string data;
  while (data.empty()) {
    const std::string text = reader.line();
    const std::vector<std::string> w = Reader::words(text);
    if (w.empty() || text[0] == '#') continue;
    const std::vector<std::string> rest(w.begin() + 1, w.end());
    if (w[0] == "VERSION" || w[0] == "WIDTH" || w[0] == "HEIGHT" || w[0] == "VIEWPOINT") continue;
    if (w[0] == "FIELDS")
      fields = rest;
    else if (w[0] == "SIZE")
      sizes = rest;
    else if (w[0] == "TYPE")
      types = rest;
    else if (w[0] == "COUNT") {
      counts = rest;
      // PCL's widest descriptors (shape contexts) have 1980 values; more is no cloud, and an
      // unbounded count would make a property per value before the data is reached.
      constexpr long long kMostValuesPerField = 4096;
      for (std::size_t f = 0; f < counts.size(); ++f) {
        const long long count = reader.count(counts[f]);
        if (count < 1 || count > kMostValuesPerField) {
          reader.failLine("COUNT of '" + (f < fields.size() ? fields[f] : "field " + std::to_string(f + 1)) +
                          "' is " + counts[f] + "; expected 1 to " + std::to_string(kMostValuesPerField) +
                          " values per field");
        }
      }
    } else if (w[0] == "POINTS" && w.size() == 2)
      points = reader.count(w[1]);
    else if (w[0] == "DATA" && w.size() == 2)
      data = w[1];
    else
      reader.failLine("unexpected header line '" + text + "'");
  }
  if (fields.empty() || sizes.size() != fields.size() || types.size() != fields.size() ||
      (!counts.empty() && counts.size() != fields.size())) {
    reader.failLine("expected FIELDS, SIZE, TYPE (and COUNT) lines of the same length before DATA");
  }
  if (points < 0) reader.failLine("expected a POINTS line before DATA");
  if (data != "ascii" && data != "binary" && data != "binary_compressed")
    reader.failLine("expected DATA ascii, binary or binary_compressed, got '" + data + "'");
  std::vector<Property> properties;
  std::size_t row_size = 0;
  for (std::size_t f = 0; f < fields.size(); ++f) {
    const long long count = counts.empty() ? 1 : reader.count(counts[f]);  // 1 to 4096, as read
    const int size = static_cast<int>(std::min(reader.count(sizes[f]), 16LL));
    std::string type;
    if (types[f] == "F" && size == 4)
      type = "float";
    else if (types[f] == "F" && size == 8)
      type = "double";
    else if (types[f] == "U" && size == 1)
      type = "uchar";
    else if (types[f] == "U" && size == 2)
      type = "ushort";
    else if (types[f] == "U" && size == 4)
      type = "uint";
    else if (types[f] == "I" && size == 1)
      type = "char";
    else if (types[f] == "I" && size == 2)
      type = "short";
    else if (types[f] == "I" && size == 4)
      type = "int";
    else
      reader.failLine("unsupported field type " + types[f] + " of size " + sizes[f] + " for '" + fields[f] +
                      "'");
    for (long long c = 0; c < count; ++c) {
      properties.push_back({count == 1 ? fields[f] : fields[f] + "_" + std::to_string(c), type, size});
      row_size += static_cast<std::size_t>(size);
    }
  }
  if (data == "binary_compressed")
    decompressColumns(reader, properties, static_cast<std::size_t>(points), row_size);
  const bool binary = data != "ascii";
  if (binary && static_cast<unsigned long long>(points) >
                    (reader.bytes_.size() - reader.at_) / std::max<std::size_t>(1, row_size)) {
    reader.failByte(reader.at_, "the file ends inside the point data: expected " + std::to_string(points) +
                                    " points of " + std::to_string(row_size) + " bytes");
  }
  return fromRows(reader, properties, points, binary, false, row_size);
}

PointCloud readText(Reader& reader, bool csv) {
  PointCloud cloud;
  std::vector<std::string> names;
  if (csv) {
    std::string header = reader.line();
    std::replace(header.begin(), header.end(), ',', ' ');
    names = Reader::words(header);
    if (names.size() < 3) reader.failLine("expected a header 'x_mm,y_mm,z_mm[,attributes...]'");
  }
  while (reader.at_ < reader.bytes_.size()) {
    std::string text = reader.line();
    if (text.empty()) continue;
    if (csv) std::replace(text.begin(), text.end(), ',', ' ');
    const std::vector<std::string> cells = Reader::words(text);
    if (cells.size() < 3 || (csv && cells.size() != names.size())) {
      reader.failLine(
          expectedGot(std::to_string(csv ? names.size() : 3) + " values", std::to_string(cells.size())));
    }
    std::vector<double> values(cells.size());
    for (std::size_t c = 0; c < (csv ? cells.size() : 3); ++c) {
      // from_chars, not stod: the same in every locale, and it names the line.
      const auto [end, error] =
          std::from_chars(cells[c].data(), cells[c].data() + cells[c].size(), values[c]);
      if (error != std::errc() || end != cells[c].data() + cells[c].size())
        reader.failLine("expected a number, got '" + cells[c] + "'");
    }
    cloud.positions.emplace_back(mmToM(values[0]), mmToM(values[1]), mmToM(values[2]));
    for (std::size_t c = 3; csv && c < cells.size(); ++c) cloud.scalars[names[c]].push_back(values[c]);
  }
  return cloud;
}

}  // namespace

std::string CloudReadReport::summary() const {
  if (without_coordinates == 0) return {};
  return std::to_string(points_in_file - without_coordinates) + " of " + std::to_string(points_in_file) +
         " points kept: " + std::to_string(without_coordinates) + " had no coordinates";
}

PointCloud readPointCloud(const std::filesystem::path& file, CloudReadReport* report) {
  Reader reader(file);
  PointCloud cloud;
  switch (cloudFormatOf(file)) {
    case CloudFormat::kPly:
      cloud = readPly(reader);
      break;
    case CloudFormat::kPcd:
      cloud = readPcd(reader);
      break;
    case CloudFormat::kXyz:
      cloud = readText(reader, false);
      break;
    case CloudFormat::kCsv:
      cloud = readText(reader, true);
      break;
  }
  // No fit, view or export downstream may see a point without coordinates.
  const std::vector<std::size_t> finite = finiteIndices(cloud);
  if (report != nullptr) *report = {cloud.size(), cloud.size() - finite.size()};
  if (finite.size() == cloud.size()) return cloud;
  PointCloud kept;
  kept.positions.reserve(finite.size());
  for (std::size_t i : finite) kept.positions.push_back(cloud.positions[i]);
  for (const auto& [name, values] : cloud.scalars) {
    std::vector<double>& kept_values = kept.scalars[name];
    kept_values.reserve(finite.size());
    for (std::size_t i : finite) kept_values.push_back(values[i]);
  }
  return kept;
}

}  // namespace hx::io
