#include "common/mesh/io.h"

#include "common/io/atomic_file.h"

#include <limits>
#include <ostream>
#include <string>

namespace psm::mesh {

namespace {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

/// A field as a VTK data array; 2-component vectors get z = 0, so ParaView sees vectors.
void write_field(std::ostream& out, const Field& f, std::size_t n_entities, const char* kind) {
  if (f.n_components < 1 || f.values.size() != n_entities * f.n_components)
    throw std::invalid_argument("write_vtu: " + std::string(kind) + " field '" + f.name + "' has " +
                                std::to_string(f.values.size()) + " values, expected " +
                                std::to_string(f.n_components) + " x " +
                                std::to_string(n_entities));
  const int n_out = f.n_components == 2 ? 3 : f.n_components;
  out << "        <DataArray type=\"Float64\" Name=\"" << xml_escape(f.name)
      << "\" NumberOfComponents=\"" << n_out << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n_entities; ++i) {
    out << "         ";
    for (int c = 0; c < f.n_components; ++c)
      out << ' ' << f.values[i * f.n_components + c];
    if (f.n_components == 2) out << " 0";
    out << '\n';
  }
  out << "        </DataArray>\n";
}

} // namespace

void write_vtu(const std::string& path, const Mesh& mesh, const std::vector<Field>& point_fields,
               const std::vector<Field>& cell_fields) {
  const std::size_t n_points = mesh.points.size(), n_cells = mesh.triangles.size();
  psm::io::AtomicFile file(path);
  std::ostream& out = file.stream();
  out.precision(std::numeric_limits<double>::max_digits10); // round trip: node tags, coordinates
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
         "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << n_points << "\" NumberOfCells=\"" << n_cells << "\">\n";
  out << "      <PointData>\n";
  for (const Field& f : point_fields)
    write_field(out, f, n_points, "point");
  out << "      </PointData>\n      <CellData>\n";
  if (mesh.region.size() == n_cells) {
    out << "        <DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">\n";
    for (int r : mesh.region)
      out << "          " << r << '\n';
    out << "        </DataArray>\n";
  }
  for (const Field& f : cell_fields)
    write_field(out, f, n_cells, "cell");
  out << "      </CellData>\n      <Points>\n"
         "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Point& p : mesh.points)
    out << "          " << p.x << ' ' << p.y << " 0\n";
  out << "        </DataArray>\n      </Points>\n      <Cells>\n"
         "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& t : mesh.triangles)
    out << "          " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  out << "        </DataArray>\n"
         "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < n_cells; ++c)
    out << "          " << 3 * (c + 1) << '\n';
  out << "        </DataArray>\n"
         "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < n_cells; ++c)
    out << "          5\n"; // VTK_TRIANGLE
  out << "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n"
         "</VTKFile>\n";
  file.commit();
}

} // namespace psm::mesh
