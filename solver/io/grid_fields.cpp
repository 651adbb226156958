#include "io/grid_fields.hpp"

#include <cstdio>

namespace dem2d {

namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// an XML comment may not hold "--"
std::string xml_comment(std::string c) {
  for (std::size_t k = c.find("--"); k != std::string::npos; k = c.find("--", k)) c.replace(k, 2, "- -");
  return "<!-- " + c + " -->\n";
}

}  // namespace

std::string grid_fields_csv(const GridFields& g) {
  std::string out;
  for (const std::string& c : g.comments) out += "# " + c + "\n";
  out += "i,j,x_m,y_m";
  for (const auto& f : g.fields)
    for (const auto& c : f.columns) out += "," + c;
  out += "\n";
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t cell = static_cast<std::size_t>(i) + static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(j);
      out += std::to_string(i) + "," + std::to_string(j) + "," + num(g.x0 + (i + 0.5) * g.dx) + "," + num(g.y0 + (j + 0.5) * g.dy);
      for (const auto& f : g.fields)
        for (const auto& v : f.values) out += "," + num(v[cell]);
      out += "\n";
    }
  return out;
}

std::string grid_fields_vti(const GridFields& g, double time_s) {
  std::string out = "<?xml version=\"1.0\"?>\n";
  for (const std::string& c : g.comments) out += xml_comment(c);
  out += "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  const std::string extent = "0 " + std::to_string(g.nx) + " 0 " + std::to_string(g.ny) + " 0 0";
  out += "  <ImageData WholeExtent=\"" + extent + "\" Origin=\"" + num(g.x0) + " " + num(g.y0) + " 0\" Spacing=\"" + num(g.dx) + " " + num(g.dy) +
         " 1\">\n";
  out += "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TIME\" NumberOfTuples=\"1\" format=\"ascii\">" + num(time_s) +
         "</DataArray>\n    </FieldData>\n";
  out += "    <Piece Extent=\"" + extent + "\">\n      <CellData>\n";
  const std::size_t cells = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
  for (const auto& f : g.fields) {
    // VTK's components: a scalar 1, a vector 3 (x, y, 0), a tensor 9 (row-major 3 x 3)
    const std::size_t nc = f.values.size() == 1 ? 1 : f.values.size() == 2 ? 3 : 9;
    out += "        <DataArray type=\"Float64\" Name=\"" + f.name + "\" NumberOfComponents=\"" + std::to_string(nc) + "\" format=\"ascii\">\n";
    for (std::size_t cell = 0; cell < cells; ++cell) {
      out += "         ";
      if (nc == 1) out += " " + num(f.values[0][cell]);
      else if (nc == 3) out += " " + num(f.values[0][cell]) + " " + num(f.values[1][cell]) + " 0";
      else
        out += " " + num(f.values[0][cell]) + " " + num(f.values[1][cell]) + " 0 " + num(f.values[2][cell]) + " " + num(f.values[3][cell]) + " 0 0 0 0";
      out += "\n";
    }
    out += "        </DataArray>\n";
  }
  out += "      </CellData>\n    </Piece>\n  </ImageData>\n</VTKFile>\n";
  return out;
}

std::string grid_fields_collection(const std::vector<std::pair<double, std::string>>& frames) {
  std::string o = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
  for (const auto& [t, file] : frames) o += "<DataSet timestep=\"" + num(t) + "\" group=\"\" part=\"0\" file=\"" + file + "\"/>\n";
  return o + "</Collection>\n</VTKFile>\n";
}

}  // namespace dem2d
