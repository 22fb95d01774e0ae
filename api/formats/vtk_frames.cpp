#include "api/formats/vtk_frames.hpp"

#include <bit>
#include <cstdint>
#include <cctype>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace dambreak::api {

namespace {

static_assert(std::endian::native == std::endian::little, "the files say byte_order=\"LittleEndian\"");

// The arrays of one file: each a DataArray tag in the XML and a block in the appended section
// (a UInt64 byte count, then its bytes). Blocks are laid out in the reverse order of their tags:
// meshio finds a tag by offset while it rewrites offsets, and with blocks in tag order one
// rewritten offset can equal a later block's (seen: rho's became the points', 25632).
class Arrays {
 public:
  template <class T>
  void add(const std::string& attributes, const std::vector<T>& values) {
    std::string block(sizeof(std::uint64_t) + values.size() * sizeof(T), '\0');
    const std::uint64_t n = values.size() * sizeof(T);
    std::memcpy(block.data(), &n, sizeof n);
    if (n) std::memcpy(block.data() + sizeof n, values.data(), n);
    entries_.push_back({attributes, std::move(block), 0});
  }
  void layout() {  // last tag first in the appended section
    std::size_t offset = 0;
    for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) it->offset = offset, offset += it->block.size();
  }
  std::string tag(std::size_t k, const std::string& indent) const {
    return indent + "<DataArray " + entries_[k].attributes + " format=\"appended\" offset=\"" + std::to_string(entries_[k].offset) + "\"/>\n";
  }
  std::string appended() const {
    std::string out;
    for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) out += it->block;
    return out;
  }

 private:
  struct Entry {
    std::string attributes, block;
    std::size_t offset;
  };
  std::vector<Entry> entries_;
};

std::string xml_name(const std::string& s) {  // field names are ours, but never let one break the XML
  std::string out;
  for (char ch : s) out += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_') ? ch : '_';
  return out;
}

// Points (at z = 0 where z is empty) with their fields, and cells of one VTK type, each `per_cell` points in order.
std::string unstructured_grid(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z,
                              const std::vector<std::pair<std::string, std::vector<double>>>& fields, const std::vector<std::int64_t>& connectivity,
                              std::size_t per_cell, std::uint8_t cell_type) {
  const std::size_t n = x.size(), cells = connectivity.size() / per_cell;
  if (y.size() != n || (!z.empty() && z.size() != n)) throw std::invalid_argument("x, y and z differ in length");
  Arrays arrays;
  for (const auto& [name, values] : fields) {
    if (values.size() != n) throw std::invalid_argument("field '" + name + "' has " + std::to_string(values.size()) + " values for " + std::to_string(n) + " points");
    arrays.add("type=\"Float64\" Name=\"" + xml_name(name) + "\"", values);
  }
  std::vector<double> xyz(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) xyz[3 * i] = x[i], xyz[3 * i + 1] = y[i], xyz[3 * i + 2] = z.empty() ? 0.0 : z[i];
  std::vector<std::int64_t> offsets(cells);
  for (std::size_t c = 0; c < cells; ++c) offsets[c] = static_cast<std::int64_t>((c + 1) * per_cell);
  arrays.add("type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"", xyz);
  arrays.add("type=\"Int64\" Name=\"connectivity\"", connectivity);
  arrays.add("type=\"Int64\" Name=\"offsets\"", offsets);
  arrays.add("type=\"UInt8\" Name=\"types\"", std::vector<std::uint8_t>(cells, cell_type));
  arrays.layout();
  const std::size_t f = fields.size();
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << cells << "\">\n"
      << "      <PointData>\n";
  for (std::size_t k = 0; k < f; ++k) xml << arrays.tag(k, "        ");
  xml << "      </PointData>\n      <Points>\n" << arrays.tag(f, "        ") << "      </Points>\n      <Cells>\n"
      << arrays.tag(f + 1, "        ") << arrays.tag(f + 2, "        ") << arrays.tag(f + 3, "        ") << "      </Cells>\n"
      << "    </Piece>\n"
      << "  </UnstructuredGrid>\n"
      << "  <AppendedData encoding=\"raw\">\n_" << arrays.appended() << "\n  </AppendedData>\n"
      << "</VTKFile>\n";
  return xml.str();
}

}  // namespace

std::string vtu_points(const PointSet& ps) {
  std::vector<std::int64_t> connectivity(ps.x.size());
  for (std::size_t i = 0; i < connectivity.size(); ++i) connectivity[i] = static_cast<std::int64_t>(i);
  return unstructured_grid(ps.x, ps.y, ps.z, ps.fields, connectivity, 1, 1);  // VTK_VERTEX
}

std::string vtu_outlines(const std::vector<Outline>& outlines) {
  std::vector<double> x, y, part;
  std::vector<std::int64_t> connectivity;
  for (std::size_t k = 0; k < outlines.size(); ++k) {
    const auto& [points, closed] = outlines[k];
    const std::size_t first = x.size();
    for (const Point& p : points) x.push_back(p.x), y.push_back(p.y), part.push_back(static_cast<double>(k));
    const std::size_t n = points.size(), segments = n < 2 ? 0 : (closed ? n : n - 1);
    for (std::size_t i = 0; i < segments; ++i)
      connectivity.push_back(static_cast<std::int64_t>(first + i)), connectivity.push_back(static_cast<std::int64_t>(first + (i + 1) % n));
  }
  return unstructured_grid(x, y, {}, {{"outline", part}}, connectivity, 2, 3);  // VTK_LINE
}

std::string frame_vtu(const nlohmann::json& result, std::size_t k) {
  if (!result.contains("frames") || k >= result["frames"].size()) throw std::invalid_argument("no frame " + std::to_string(k));
  const nlohmann::json& fields = result["frames"][k]["fields"];
  if (!fields.contains("x") || !fields.contains("y")) throw std::invalid_argument("the frame holds no positions: ask for fields x and y");
  PointSet ps;
  ps.x = fields["x"].get<std::vector<double>>();
  ps.y = fields["y"].get<std::vector<double>>();
  if (fields.contains("z")) ps.z = fields["z"].get<std::vector<double>>();  // a 3D frame
  for (const auto& [name, values] : fields.items())
    if (name != "x" && name != "y" && name != "z") ps.fields.emplace_back(name, values.get<std::vector<double>>());
  return vtu_points(ps);
}

std::string pvd_collection(const std::vector<std::pair<double, std::string>>& files) {
  std::ostringstream xml;
  xml.precision(17);
  xml << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& [t, file] : files) xml << "    <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << file << "\"/>\n";
  xml << "  </Collection>\n</VTKFile>\n";
  return xml.str();
}

}  // namespace dambreak::api
