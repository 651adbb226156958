#include "io/vtk_polydata.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <type_traits>

#ifdef DEM2D_HAVE_ZLIB
#include <zlib.h>
#endif

namespace dem2d {

std::size_t VtkPolyData::point(double px, double py) {
  x.push_back(px);
  y.push_back(py);
  const std::size_t k = x.size() - 1;
  connectivity.push_back(static_cast<std::int64_t>(k));
  return k;
}

void VtkPolyData::segment(double x0, double y0, double x1, double y1) {
  point(x0, y0);
  point(x1, y1);
  end_cell();
}

namespace {

VtkArray& array_in(std::deque<VtkArray>& arrays, const std::string& name, VtkArray::Type type, int components) {
  for (VtkArray& a : arrays)
    if (a.name == name) return a;
  arrays.push_back({name, type, components, {}});
  return arrays.back();
}

template <class T>
void put_le(std::string& out, T v) {  // little-endian, whatever the host
  static_assert(sizeof(T) == 4 || sizeof(T) == 8, "32 or 64 bits");
  std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t> bits;
  std::memcpy(&bits, &v, sizeof v);
  for (std::size_t k = 0; k < sizeof v; ++k) out.push_back(static_cast<char>((bits >> (8 * k)) & 0xFF));
}

// One array's appended block: a UInt64 header and the data (VTK file formats, "Appended data").
std::string appended_block(const std::string& raw) {
  std::string out;
#ifdef DEM2D_HAVE_ZLIB
  constexpr std::size_t kBlockBytes = 32768;  // VTK's own writer's block size
  // compressed: [#blocks][block size][size of the last, partial block (0: full)][compressed size of each], then the blocks
  const std::size_t blocks = (raw.size() + kBlockBytes - 1) / kBlockBytes;
  std::vector<std::string> packed(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t n = std::min(kBlockBytes, raw.size() - b * kBlockBytes);
    uLongf size = compressBound(static_cast<uLong>(n));
    packed[b].resize(size);
    if (compress2(reinterpret_cast<Bytef*>(&packed[b][0]), &size, reinterpret_cast<const Bytef*>(raw.data() + b * kBlockBytes),
                  static_cast<uLong>(n), Z_DEFAULT_COMPRESSION) != Z_OK)
      throw std::runtime_error("zlib could not compress a VTK array");
    packed[b].resize(size);
  }
  put_le<std::uint64_t>(out, blocks);
  put_le<std::uint64_t>(out, kBlockBytes);
  put_le<std::uint64_t>(out, raw.size() % kBlockBytes);
  for (const std::string& p : packed) put_le<std::uint64_t>(out, p.size());
  for (const std::string& p : packed) out += p;
#else
  put_le<std::uint64_t>(out, raw.size());  // uncompressed: [#bytes], then the data
  out += raw;
#endif
  return out;
}

class Writer {
 public:
  Writer(VtkEncoding e) : encoding_(e) {}

  // A DataArray element: inline text (ascii) or a reference into the appended block (binary).
  void array(const char* type, const std::string& name, int components, const std::string& raw, const std::string& text) {
    xml_ += std::string("<DataArray type=\"") + type + "\" Name=\"" + name + "\" NumberOfComponents=\"" + std::to_string(components) + "\"";
    if (encoding_ == VtkEncoding::ascii) {
      xml_ += " format=\"ascii\">\n" + text + "</DataArray>\n";
    } else {
      xml_ += " format=\"appended\" offset=\"" + std::to_string(appended_.size()) + "\"/>\n";
      appended_ += appended_block(raw);
    }
  }

  void doubles(const std::string& name, int components, const std::vector<double>& v) {
    std::string raw, text;
    char b[32];
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (encoding_ == VtkEncoding::binary) put_le<double>(raw, v[k]);
      else {
        std::snprintf(b, sizeof b, "%.17g", v[k]);
        text += b;
        text += (k + 1) % static_cast<std::size_t>(components) == 0 ? '\n' : ' ';
      }
    }
    array("Float64", name, components, raw, text);
  }

  template <class Int>
  void integers(const char* type, const std::string& name, int components, const std::vector<Int>& v) {
    std::string raw, text;
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (encoding_ == VtkEncoding::binary) {
        if (std::strcmp(type, "Int32") == 0) put_le<std::int32_t>(raw, static_cast<std::int32_t>(v[k]));
        else put_le<std::int64_t>(raw, static_cast<std::int64_t>(v[k]));
      } else {
        text += std::to_string(static_cast<long long>(v[k]));
        text += (k + 1) % static_cast<std::size_t>(components) == 0 ? '\n' : ' ';
      }
    }
    array(type, name, components, raw, text);
  }

  void data_array(const VtkArray& a) {
    if (a.type == VtkArray::int32) integers("Int32", a.name, a.components, a.values);
    else doubles(a.name, a.components, a.values);
  }

  std::string& xml() { return xml_; }
  std::string finish() {
    if (encoding_ == VtkEncoding::binary) xml_ += "<AppendedData encoding=\"raw\">\n_" + appended_ + "\n</AppendedData>\n";
    return xml_ + "</VTKFile>\n";
  }

 private:
  VtkEncoding encoding_;
  std::string xml_, appended_;
};

}  // namespace

VtkArray& VtkPolyData::cell_array(const std::string& name, VtkArray::Type type, int components) { return array_in(cell_data, name, type, components); }
VtkArray& VtkPolyData::point_array(const std::string& name, VtkArray::Type type, int components) { return array_in(point_data, name, type, components); }

std::string vtk_compression() {
#ifdef DEM2D_HAVE_ZLIB
  return std::string("zlib ") + zlibVersion();
#else
  return "none";
#endif
}

std::string vtk_polydata_xml(const VtkPolyData& d, double time_s, VtkEncoding encoding) {
  Writer w(encoding);
  std::string& o = w.xml();
  o = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"";
  if (encoding == VtkEncoding::binary && vtk_compression() != "none") o += " compressor=\"vtkZLibDataCompressor\"";
  char t[64];
  std::snprintf(t, sizeof t, "%.17g", time_s);
  o += ">\n<PolyData>\n<FieldData>\n<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">\n" + std::string(t) +
       "\n</DataArray>\n</FieldData>\n";
  const char* cells = d.cells == VtkPolyData::verts ? "Verts" : "Lines";
  o += "<Piece NumberOfPoints=\"" + std::to_string(d.x.size()) + "\" NumberOf" + std::string(cells) + "=\"" + std::to_string(d.offsets.size()) + "\">\n";
  std::vector<double> xyz;
  xyz.reserve(3 * d.x.size());
  for (std::size_t k = 0; k < d.x.size(); ++k) xyz.insert(xyz.end(), {d.x[k], d.y[k], 0.0});
  o += "<Points>\n";
  w.doubles("position", 3, xyz);
  o += "</Points>\n<PointData>\n";
  for (const VtkArray& a : d.point_data) w.data_array(a);
  o += "</PointData>\n<CellData>\n";
  for (const VtkArray& a : d.cell_data) w.data_array(a);
  o += "</CellData>\n<" + std::string(cells) + ">\n";
  w.integers("Int64", "connectivity", 1, d.connectivity);
  w.integers("Int64", "offsets", 1, d.offsets);
  o += "</" + std::string(cells) + ">\n</Piece>\n</PolyData>\n";
  return w.finish();
}

}  // namespace dem2d
