// XML VTK writing (docs/formats.md "VTK"): the appended-data layout of VTK's XML formats,
// with UInt64 headers and optional vtkZLibDataCompressor blocks.
#include "io/VtkWriter.h"

#include "io/AtomicFile.h"
#include "io/NumberText.h"

#include <bit>
#include <cstring>
#include <zlib.h>

namespace vbox::io {

static_assert(std::endian::native == std::endian::little, "the VTK files are declared LittleEndian");

namespace {

constexpr std::uint64_t kZlibBlockSize = 1 << 15;
constexpr std::uint8_t kVtkVertex = 1;
constexpr std::uint8_t kVtkLine = 3;

/// Collects the XML of the data arrays and the binary block they point to.
class AppendedArrays {
public:
  explicit AppendedArrays(VtkEncoding encoding) : encoding_(encoding) {}

  template <typename T>
  void add(std::string &xml, const char *vtkType, const char *name, int components, const std::vector<T> &values,
           const char *indent, const char *extraAttributes = "") {
    xml += indent;
    xml += "<DataArray type=\"";
    xml += vtkType;
    xml += "\" Name=\"";
    xml += name;
    xml += "\"";
    if (components > 1)
      xml += " NumberOfComponents=\"" + std::to_string(components) + "\"";
    xml += extraAttributes;
    xml += " format=\"appended\" offset=\"" + std::to_string(data_.size()) + "\"/>\n";
    append(reinterpret_cast<const char *>(values.data()), values.size() * sizeof(T));
  }

  const std::string &data() const { return data_; }

private:
  void appendHeader(std::uint64_t v) { data_.append(reinterpret_cast<const char *>(&v), sizeof v); }

  void append(const char *bytes, std::uint64_t size) {
    if (encoding_ == VtkEncoding::Raw) {
      appendHeader(size);
      data_.append(bytes, size);
      return;
    }
    std::uint64_t blocks = (size + kZlibBlockSize - 1) / kZlibBlockSize;
    std::uint64_t last = size % kZlibBlockSize;
    appendHeader(blocks);
    appendHeader(kZlibBlockSize);
    appendHeader(last);
    size_t sizesAt = data_.size();
    for (std::uint64_t b = 0; b < blocks; ++b)
      appendHeader(0);
    for (std::uint64_t b = 0; b < blocks; ++b) {
      std::uint64_t n = std::min<std::uint64_t>(kZlibBlockSize, size - b * kZlibBlockSize);
      uLongf packed = compressBound(static_cast<uLong>(n));
      std::string block(packed, '\0');
      int rc = compress2(reinterpret_cast<Bytef *>(block.data()), &packed,
                         reinterpret_cast<const Bytef *>(bytes + b * kZlibBlockSize), static_cast<uLong>(n), 6);
      // compress2 fails only for lack of memory or a too-small buffer, both excluded here.
      (void)rc;
      std::uint64_t packedSize = packed;
      std::memcpy(data_.data() + sizesAt + 8 * b, &packedSize, sizeof packedSize);
      data_.append(block.data(), packed);
    }
  }

  VtkEncoding encoding_;
  std::string data_;
};

std::string fileHead(VtkEncoding encoding) {
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                    "byte_order=\"LittleEndian\" header_type=\"UInt64\"";
  if (encoding == VtkEncoding::Zlib)
    xml += " compressor=\"vtkZLibDataCompressor\"";
  xml += ">\n  <UnstructuredGrid>\n";
  return xml;
}

std::string fileTail(const std::string &xml, const AppendedArrays &arrays) {
  std::string out = xml;
  out += "  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
  out += arrays.data();
  out += "\n  </AppendedData>\n</VTKFile>\n";
  return out;
}

void addTimeFields(std::string &xml, AppendedArrays &arrays, const Frame &frame) {
  xml += "    <FieldData>\n";
  arrays.add(xml, "Float64", "TIME", 1, std::vector<double>{frame.time}, "      ", " NumberOfTuples=\"1\"");
  arrays.add(xml, "UInt64", "STEP", 1, std::vector<std::uint64_t>{frame.step}, "      ", " NumberOfTuples=\"1\"");
  xml += "    </FieldData>\n";
}

/// The cell arrays (VTK's connectivity, offsets, types), the end of a piece and the file.
std::string finishPiece(std::string &xml, AppendedArrays &arrays, const std::vector<std::int64_t> &connectivity,
                        const std::vector<std::int64_t> &offsets, const std::vector<std::uint8_t> &types) {
  const char *in = "        ";
  xml += "      <Cells>\n";
  arrays.add(xml, "Int64", "connectivity", 1, connectivity, in);
  arrays.add(xml, "Int64", "offsets", 1, offsets, in);
  arrays.add(xml, "UInt8", "types", 1, types, in);
  xml += "      </Cells>\n    </Piece>\n";
  return fileTail(xml, arrays);
}

template <typename T> std::vector<T> copyOf(std::span<const T> s) { return std::vector<T>(s.begin(), s.end()); }

std::vector<double> interleave3(std::span<const double> a, std::span<const double> b, std::span<const double> c) {
  std::vector<double> v(a.size() * 3);
  for (size_t i = 0; i < a.size(); ++i) {
    v[3 * i] = a[i];
    v[3 * i + 1] = b[i];
    v[3 * i + 2] = c.empty() ? 0.0 : c[i];
  }
  return v;
}

} // namespace

std::string formatParticlesVtu(const Frame &frame, VtkEncoding encoding) {
  const ParticleColumns &p = frame.particles;
  const size_t n = p.size(), nb = frame.bonds.size();
  AppendedArrays arrays(encoding);
  std::string xml = fileHead(encoding);
  addTimeFields(xml, arrays, frame);
  xml += "    <Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfCells=\"" + std::to_string(n + nb) + "\">\n";

  const char *in = "        ";
  xml += "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  arrays.add(xml, "UInt64", "id", 1, copyOf(p.id), in);
  arrays.add(xml, "Float64", "radius", 1, copyOf(p.radius), in);
  arrays.add(xml, "Float64", "velocity", 3, interleave3(p.vx, p.vy, {}), in);
  arrays.add(xml, "Float64", "spin", 1, copyOf(p.spin), in);
  arrays.add(xml, "Float64", "force", 3, interleave3(p.fx, p.fy, {}), in);
  arrays.add(xml, "UInt8", "colour", 1, copyOf(p.colour), in);
  arrays.add(xml, "Int32", "group", 1, copyOf(p.group), in);
  arrays.add(xml, "UInt8", "fixed", 1, copyOf(p.fixFlags), in);
  if (p.hasStress())
    arrays.add(xml, "Float64", "stress_xx_yy_xy", 3, interleave3(p.sxx, p.syy, p.sxy), in);
  xml += "      </PointData>\n";

  xml += "      <CellData Scalars=\"cell_kind\">\n";
  std::vector<std::uint8_t> kind(n + nb, 0), intact(n + nb, 0);
  std::vector<double> bondForce(n + nb, 0.0);
  for (size_t k = 0; k < nb; ++k) {
    kind[n + k] = 1;
    intact[n + k] = frame.bonds[k].intact ? 1 : 0;
    bondForce[n + k] = frame.bonds[k].normalForce;
  }
  arrays.add(xml, "UInt8", "cell_kind", 1, kind, in);
  arrays.add(xml, "UInt8", "bond_intact", 1, intact, in);
  arrays.add(xml, "Float64", "bond_normal_force", 1, bondForce, in);
  xml += "      </CellData>\n";

  xml += "      <Points>\n";
  arrays.add(xml, "Float64", "Points", 3, interleave3(p.x, p.y, {}), in);
  xml += "      </Points>\n";

  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  connectivity.reserve(n + 2 * nb);
  offsets.reserve(n + nb);
  types.reserve(n + nb);
  for (size_t i = 0; i < n; ++i) {
    connectivity.push_back(static_cast<std::int64_t>(i));
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(kVtkVertex);
  }
  for (const BondLink &b : frame.bonds) {
    connectivity.push_back(b.a);
    connectivity.push_back(b.b);
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(kVtkLine);
  }
  return finishPiece(xml, arrays, connectivity, offsets, types);
}

std::string formatWallsVtu(const Frame &frame, VtkEncoding encoding) {
  const size_t nw = frame.walls.size();
  AppendedArrays arrays(encoding);
  std::string xml = fileHead(encoding);
  addTimeFields(xml, arrays, frame);
  xml += "    <Piece NumberOfPoints=\"" + std::to_string(2 * nw) + "\" NumberOfCells=\"" + std::to_string(nw) +
         "\">\n";
  std::vector<double> points;
  std::vector<std::int64_t> ids, connectivity, offsets;
  std::vector<std::uint8_t> colour, types;
  std::vector<double> velocity;
  for (size_t k = 0; k < nw; ++k) {
    const WallSegment &w = frame.walls[k];
    points.insert(points.end(), {w.x1, w.y1, 0.0, w.x2, w.y2, 0.0});
    ids.push_back(w.id);
    colour.push_back(static_cast<std::uint8_t>(w.colour));
    velocity.insert(velocity.end(), {w.vx, w.vy, 0.0});
    connectivity.push_back(static_cast<std::int64_t>(2 * k));
    connectivity.push_back(static_cast<std::int64_t>(2 * k + 1));
    offsets.push_back(static_cast<std::int64_t>(2 * k + 2));
    types.push_back(kVtkLine);
  }
  const char *in = "        ";
  xml += "      <CellData Scalars=\"wall_id\">\n";
  arrays.add(xml, "Int64", "wall_id", 1, ids, in);
  arrays.add(xml, "UInt8", "colour", 1, colour, in);
  arrays.add(xml, "Float64", "velocity", 3, velocity, in);
  xml += "      </CellData>\n      <Points>\n";
  arrays.add(xml, "Float64", "Points", 3, points, in);
  xml += "      </Points>\n";
  return finishPiece(xml, arrays, connectivity, offsets, types);
}

PvdCollection::PvdCollection(std::string dir, std::string name, VtkEncoding encoding)
    : dir_(std::move(dir)), name_(std::move(name)), encoding_(encoding) {}

IoStatus PvdCollection::addFrame(const Frame &frame) {
  if (IoStatus s = writeFileAtomically(steppedFileName(dir_, "particles_", frame.step, ".vtu"),
                                       formatParticlesVtu(frame, encoding_));
      !s.ok())
    return s;
  if (IoStatus s = writeFileAtomically(steppedFileName(dir_, "walls_", frame.step, ".vtu"),
                                       formatWallsVtu(frame, encoding_));
      !s.ok())
    return s;
  // A frame written twice at the same step (e.g. CYC 0 around an output) replaces its entry.
  while (!entries_.empty() && entries_.back().step >= frame.step)
    entries_.pop_back();
  entries_.push_back(Entry{frame.step, frame.time});
  return writeFileAtomically(pvdPath(), formatPvd());
}

std::string PvdCollection::formatPvd() const {
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" "
                    "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <Collection>\n";
  for (const Entry &e : entries_) {
    std::string time;
    appendNumber(time, e.time);
    for (const char *part : {"particles_", "walls_"}) {
      xml += "    <DataSet timestep=\"" + time + "\" part=\"" + (part[0] == 'p' ? "0" : "1") + "\" file=\"" +
             steppedFileName("", part, e.step, ".vtu") + "\"/>\n";
    }
  }
  xml += "  </Collection>\n</VTKFile>\n";
  return xml;
}

IoStatus PvdCollection::resumeFrom(std::uint64_t lastStep) {
  entries_.clear();
  std::string text;
  if (IoStatus s = readWholeFile(pvdPath(), text); !s.ok())
    return s.errnum() == ENOENT ? IoStatus::success() : s;
  // Our own files: one <DataSet timestep="T" part="0" file="particles_<step>.vtu"/> per frame.
  size_t pos = 0;
  const std::string timeKey = "timestep=\"", fileKey = "file=\"particles_";
  while ((pos = text.find("<DataSet ", pos)) != std::string::npos) {
    size_t end = text.find("/>", pos);
    if (end == std::string::npos)
      return IoStatus::failure(pvdPath(), "unterminated <DataSet> element");
    std::string_view element(text.data() + pos, end - pos);
    pos = end;
    size_t f = element.find(fileKey), t = element.find(timeKey);
    if (f == std::string_view::npos)
      continue;
    if (t == std::string_view::npos)
      return IoStatus::failure(pvdPath(), "a <DataSet> without a timestep");
    size_t stepBegin = f + fileKey.size();
    std::string_view stepText = element.substr(stepBegin, element.find(".vtu", stepBegin) - stepBegin);
    size_t tEnd = element.find('"', t + timeKey.size());
    std::string_view timeText = element.substr(t + timeKey.size(), tEnd - t - timeKey.size());
    Entry e{};
    if (!parseNumber(stepText, e.step) || !parseNumber(timeText, e.time))
      return IoStatus::failure(pvdPath(), "unreadable <DataSet> step or time");
    if (e.step <= lastStep)
      entries_.push_back(e);
  }
  return IoStatus::success();
}

} // namespace vbox::io
