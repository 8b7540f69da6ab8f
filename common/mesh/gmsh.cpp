#include "common/mesh/io.h"
#include "common/mesh/mesh_detail.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

// The Gmsh reader (ASCII .msh 2.2 and 4.1): sections into a RawMesh, then the mesh.
namespace psm::mesh {

namespace {

/// Reads a text file line by line, split into whitespace-separated tokens, and formats errors
/// as "file:line: problem".
class LineReader {
public:
  explicit LineReader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw MeshError(path + ": cannot open the file");
  }

  /// The next non-empty line's tokens; false at the end of the file.
  bool next(std::vector<std::string_view>& tokens) {
    while (std::getline(in_, line_)) {
      ++line_no_;
      if (!line_.empty() && line_.back() == '\r') line_.pop_back();
      tokens.clear();
      std::size_t i = 0;
      while (i < line_.size()) {
        while (i < line_.size() && std::isspace(static_cast<unsigned char>(line_[i])))
          ++i;
        const std::size_t start = i;
        while (i < line_.size() && !std::isspace(static_cast<unsigned char>(line_[i])))
          ++i;
        if (i > start) tokens.emplace_back(line_.data() + start, i - start);
      }
      if (!tokens.empty()) return true;
    }
    return false;
  }

  /// Like next(), but the end of the file is an error inside `section` ("... expected what").
  void require(std::vector<std::string_view>& tokens, const std::string& section,
               const std::string& what) {
    if (!next(tokens)) throw error("unexpected end of file in " + section + ", expected " + what);
  }

  MeshError error(const std::string& problem) const {
    return MeshError(path_ + ":" + std::to_string(line_no_) + ": " + problem);
  }
  int line_no() const { return line_no_; }
  const std::string& path() const { return path_; }

  long long integer(std::string_view t, const std::string& what) const {
    long long v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size())
      throw error("expected an integer (" + what + "), found '" + std::string(t) + "'");
    return v;
  }
  double real(std::string_view t, const std::string& what) const {
    double v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size())
      throw error("expected a number (" + what + "), found '" + std::string(t) + "'");
    return v;
  }
  void expect_count(const std::vector<std::string_view>& t, std::size_t n,
                    const std::string& what) const {
    if (t.size() < n)
      throw error("expected " + std::to_string(n) + " values (" + what + "), found " +
                  std::to_string(t.size()));
  }
  /// A count from the file: must be >= 0 and not absurd (guards allocations).
  long long count(std::string_view t, const std::string& what) const {
    const long long n = integer(t, what);
    if (n < 0 || n > 2'000'000'000LL)
      throw error("bad count " + std::to_string(n) + " (" + what + ")");
    return n;
  }

private:
  std::string path_;
  std::ifstream in_;
  std::string line_;
  int line_no_ = 0;
};

struct RawNode {
  double x, y, z;
  int line;
  long long tag;
};

struct RawLine {
  std::array<long long, 2> nodes; ///< gmsh node tags
  int physical, line;
};

struct RawMesh {
  std::unordered_map<long long, int> node_index; ///< gmsh tag -> position in nodes
  std::vector<RawNode> nodes;
  std::vector<std::array<long long, 3>> triangles; ///< gmsh node tags
  std::vector<int> region;
  std::vector<int> triangle_line;
  std::vector<RawLine> lines;           ///< 2-node lines with a physical tag
  std::map<long long, long long> other; ///< element type -> count, of the types not read
  long long n_quads = 0, first_quad_line = 0;
  std::map<std::pair<int, int>, std::string> names; ///< (dim, tag) -> $PhysicalNames name
  /// Split quadrangles: (index of its first triangle, its fourth node's tag).
  std::vector<std::pair<std::size_t, long long>> quad_corner;
  bool has_nodes = false, has_elements = false;
  bool split_quads = false;
};

void end_section(LineReader& r, std::vector<std::string_view>& t, const std::string& name,
                 const std::string& count_note) {
  r.require(t, "$" + name, "$End" + name);
  if (t[0] != "$End" + name)
    throw r.error("expected $End" + name + " (" + count_note + "), found '" + std::string(t[0]) +
                  "'");
}

void add_node(LineReader& r, RawMesh& m, long long tag, double x, double y, double z) {
  if (!m.node_index.emplace(tag, static_cast<int>(m.nodes.size())).second)
    throw r.error("node tag " + std::to_string(tag) + " appears twice");
  m.nodes.push_back({x, y, z, r.line_no(), tag});
}

void read_nodes_v2(LineReader& r, RawMesh& m) {
  std::vector<std::string_view> t;
  r.require(t, "$Nodes", "the number of nodes");
  const long long n = r.count(t[0], "number of nodes");
  for (long long i = 0; i < n; ++i) {
    r.require(t, "$Nodes", "node " + std::to_string(i + 1) + " of " + std::to_string(n));
    if (t[0].front() == '$')
      throw r.error("expected node " + std::to_string(i + 1) + " of " + std::to_string(n) +
                    " (the count is too large?), found '" + std::string(t[0]) + "'");
    r.expect_count(t, 4, "node tag x y z");
    add_node(r, m, r.integer(t[0], "node tag"), r.real(t[1], "x"), r.real(t[2], "y"),
             r.real(t[3], "z"));
  }
  end_section(r, t, "Nodes", "the count says " + std::to_string(n) + " nodes");
}

void read_nodes_v4(LineReader& r, RawMesh& m) {
  std::vector<std::string_view> t;
  r.require(t, "$Nodes", "numEntityBlocks numNodes minNodeTag maxNodeTag");
  r.expect_count(t, 4, "numEntityBlocks numNodes minNodeTag maxNodeTag");
  const long long n_blocks = r.count(t[0], "numEntityBlocks");
  const long long n_nodes = r.count(t[1], "numNodes");
  long long n_read = 0;
  for (long long b = 0; b < n_blocks; ++b) {
    r.require(t, "$Nodes", "an entity block header");
    r.expect_count(t, 4, "entityDim entityTag parametric numNodesInBlock");
    const long long n = r.count(t[3], "numNodesInBlock");
    if (n_read + n > n_nodes)
      throw r.error("the blocks hold more nodes than numNodes = " + std::to_string(n_nodes));
    std::vector<long long> tags; // no reserve(n): n comes from the file
    for (long long i = 0; i < n; ++i) {
      r.require(t, "$Nodes", "a node tag");
      if (t.size() != 1)
        throw r.error("expected one node tag, found " + std::to_string(t.size()) + " values");
      tags.push_back(r.integer(t[0], "node tag"));
    }
    for (long long i = 0; i < n; ++i) {
      r.require(t, "$Nodes", "the coordinates of node " + std::to_string(tags[i]));
      r.expect_count(t, 3, "x y z");
      add_node(r, m, tags[i], r.real(t[0], "x"), r.real(t[1], "y"), r.real(t[2], "z"));
    }
    n_read += n;
  }
  if (n_read != n_nodes)
    throw r.error("the blocks hold " + std::to_string(n_read) + " nodes, numNodes says " +
                  std::to_string(n_nodes));
  end_section(r, t, "Nodes", "after " + std::to_string(n_blocks) + " blocks");
}

void add_triangle(LineReader& r, RawMesh& m, const std::array<long long, 3>& tri, int region) {
  m.triangles.push_back(tri);
  m.region.push_back(region);
  m.triangle_line.push_back(r.line_no());
}

/// One element of the given type whose node tags start at t[first]: 3-node triangles (type 2)
/// are kept, 4-node quadrangles (type 3) split or counted, 2-node lines (type 1) of a physical
/// group kept as edges, points (type 15) ignored, any other type counted (an error later).
void add_element(LineReader& r, RawMesh& m, const std::vector<std::string_view>& t,
                 std::size_t first, long long type, int physical) {
  const auto nodes = [&](int n) {
    r.expect_count(t, first + n, "the element's " + std::to_string(n) + " node tags");
    std::array<long long, 4> v{};
    for (int k = 0; k < n; ++k)
      v[k] = r.integer(t[first + k], "node tag");
    return v;
  };
  if (type == 2) {
    const auto v = nodes(3);
    add_triangle(r, m, {v[0], v[1], v[2]}, physical);
  } else if (type == 3) {
    const auto v = nodes(4);
    if (m.n_quads++ == 0) m.first_quad_line = r.line_no();
    if (!m.split_quads) return;
    // Split along the shorter diagonal (0-2 or 1-3), chosen in read_gmsh once the nodes are
    // known.
    add_triangle(r, m, {v[0], v[1], v[2]}, physical);
    add_triangle(r, m, {v[0], v[2], v[3]}, physical);
    m.quad_corner.push_back({m.triangles.size() - 2, v[3]});
  } else if (type == 1) {
    const auto v = nodes(2);
    if (physical != 0) m.lines.push_back({{v[0], v[1]}, physical, r.line_no()});
  } else if (type != 15) {
    ++m.other[type];
  }
}

void read_elements_v2(LineReader& r, RawMesh& m) {
  std::vector<std::string_view> t;
  r.require(t, "$Elements", "the number of elements");
  const long long n = r.count(t[0], "number of elements");
  for (long long i = 0; i < n; ++i) {
    r.require(t, "$Elements", "element " + std::to_string(i + 1) + " of " + std::to_string(n));
    if (t[0].front() == '$')
      throw r.error("expected element " + std::to_string(i + 1) + " of " + std::to_string(n) +
                    " (the count is too large?), found '" + std::string(t[0]) + "'");
    r.expect_count(t, 3, "elm-number elm-type number-of-tags");
    const long long type = r.integer(t[1], "element type");
    const long long n_tags = r.count(t[2], "number of tags");
    r.expect_count(t, 3 + static_cast<std::size_t>(n_tags), "the element's tags");
    const int physical = n_tags > 0 ? static_cast<int>(r.integer(t[3], "physical tag")) : 0;
    add_element(r, m, t, 3 + static_cast<std::size_t>(n_tags), type, physical);
  }
  end_section(r, t, "Elements", "the count says " + std::to_string(n) + " elements");
}

void read_elements_v4(LineReader& r, RawMesh& m, const std::map<std::pair<int, int>, int>& phys) {
  std::vector<std::string_view> t;
  r.require(t, "$Elements", "numEntityBlocks numElements minElementTag maxElementTag");
  r.expect_count(t, 4, "numEntityBlocks numElements minElementTag maxElementTag");
  const long long n_blocks = r.count(t[0], "numEntityBlocks");
  const long long n_elements = r.count(t[1], "numElements");
  long long n_read = 0;
  for (long long b = 0; b < n_blocks; ++b) {
    r.require(t, "$Elements", "an entity block header");
    r.expect_count(t, 4, "entityDim entityTag elementType numElementsInBlock");
    const int dim = static_cast<int>(r.integer(t[0], "entityDim"));
    const int tag = static_cast<int>(r.integer(t[1], "entityTag"));
    const long long type = r.integer(t[2], "elementType");
    const long long n = r.count(t[3], "numElementsInBlock");
    if (n_read + n > n_elements)
      throw r.error("the blocks hold more elements than numElements = " +
                    std::to_string(n_elements));
    const auto it = phys.find({dim, tag});
    const int physical = it != phys.end() ? it->second : 0;
    for (long long i = 0; i < n; ++i) {
      r.require(t, "$Elements", "an element of block " + std::to_string(b + 1));
      if (t[0].front() == '$')
        throw r.error("expected an element of block " + std::to_string(b + 1) + ", found '" +
                      std::string(t[0]) + "'");
      add_element(r, m, t, 1, type, physical);
    }
    n_read += n;
  }
  if (n_read != n_elements)
    throw r.error("the blocks hold " + std::to_string(n_read) + " elements, numElements says " +
                  std::to_string(n_elements));
  end_section(r, t, "Elements", "after " + std::to_string(n_blocks) + " blocks");
}

/// $Entities (4.1): the first physical tag of each entity, keyed by (dimension, tag).
void read_entities(LineReader& r, std::map<std::pair<int, int>, int>& phys) {
  std::vector<std::string_view> t;
  r.require(t, "$Entities", "numPoints numCurves numSurfaces numVolumes");
  r.expect_count(t, 4, "numPoints numCurves numSurfaces numVolumes");
  long long n[4];
  for (int d = 0; d < 4; ++d)
    n[d] = r.count(t[d], "number of entities");
  for (int d = 0; d < 4; ++d)
    for (long long i = 0; i < n[d]; ++i) {
      r.require(t, "$Entities", "an entity of dimension " + std::to_string(d));
      // A point: tag x y z; others: tag minX minY minZ maxX maxY maxZ; then the physical tags.
      const std::size_t at = d == 0 ? 4 : 7;
      r.expect_count(t, at + 1, "entity tag, bounding box, numPhysicalTags");
      const long long n_phys = r.count(t[at], "numPhysicalTags");
      r.expect_count(t, at + 1 + static_cast<std::size_t>(n_phys), "the physical tags");
      if (n_phys > 0)
        phys[{d, static_cast<int>(r.integer(t[0], "entity tag"))}] =
            static_cast<int>(r.integer(t[at + 1], "physical tag"));
    }
  end_section(r, t, "Entities", "after the entities");
}

/// $PhysicalNames: dim tag "name" per line.
void read_physical_names(LineReader& r, RawMesh& m) {
  std::vector<std::string_view> t;
  r.require(t, "$PhysicalNames", "the number of names");
  const long long n = r.count(t[0], "number of physical names");
  for (long long i = 0; i < n; ++i) {
    r.require(t, "$PhysicalNames", "dimension tag \"name\"");
    r.expect_count(t, 3, "dimension tag \"name\"");
    const int dim = static_cast<int>(r.integer(t[0], "dimension"));
    const int tag = static_cast<int>(r.integer(t[1], "physical tag"));
    std::string name(t[2]);
    for (std::size_t k = 3; k < t.size(); ++k)
      name += " " + std::string(t[k]);
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
      name = name.substr(1, name.size() - 2);
    m.names[{dim, tag}] = name;
  }
  end_section(r, t, "PhysicalNames", "the count says " + std::to_string(n) + " names");
}

std::string element_name(long long type) {
  switch (type) {
  case 4:
    return "4-node tetrahedra";
  case 5:
    return "8-node hexahedra";
  case 8:
    return "3-node lines";
  case 9:
    return "6-node triangles";
  case 10:
    return "9-node quadrangles";
  case 16:
    return "8-node quadrangles";
  default:
    return "elements";
  }
}

void skip_section(LineReader& r, std::string_view name) {
  const std::string section(name), end = "$End" + std::string(name.substr(1));
  std::vector<std::string_view> t;
  do
    r.require(t, section, end);
  while (t[0] != end);
}

/// The file's sections into a RawMesh: the format line, $Nodes, $Elements, $Entities and
/// $PhysicalNames; other sections skipped. Throws at the first line that is not what Gmsh writes.
RawMesh read_sections(LineReader& r, const GmshOptions& options) {
  std::vector<std::string_view> t;
  if (!r.next(t) || t[0] != "$MeshFormat")
    throw r.error("expected $MeshFormat at the start of a Gmsh .msh file");
  r.require(t, "$MeshFormat", "version file-type data-size");
  r.expect_count(t, 3, "version file-type data-size");
  const std::string version(t[0]);
  const long long file_type = r.integer(t[1], "file-type");
  if (file_type != 0) throw r.error("binary .msh not supported, save as ASCII");
  const bool v2 = version.rfind("2.", 0) == 0, v4 = version == "4.1";
  if (!v2 && !v4)
    throw r.error("unsupported .msh version " + version + ", expected 2.2 or 4.1 (ASCII)");
  skip_section(r, "$MeshFormat");

  RawMesh m;
  m.split_quads = options.split_quads;
  std::map<std::pair<int, int>, int> phys;
  while (r.next(t)) {
    const std::string_view s = t[0];
    if (s == "$Nodes") {
      if (m.has_nodes) throw r.error("a second $Nodes section");
      v2 ? read_nodes_v2(r, m) : read_nodes_v4(r, m);
      m.has_nodes = true;
    } else if (s == "$Elements") {
      if (!m.has_nodes) throw r.error("$Elements before $Nodes");
      if (m.has_elements) throw r.error("a second $Elements section");
      v2 ? read_elements_v2(r, m) : read_elements_v4(r, m, phys);
      m.has_elements = true;
    } else if (s == "$Entities" && v4) {
      read_entities(r, phys);
    } else if (s == "$PhysicalNames") {
      read_physical_names(r, m);
    } else if (!s.empty() && s[0] == '$' && s.rfind("$End", 0) != 0) {
      skip_section(r, s); // anything else we do not need
    } else {
      throw r.error("expected a section ($Nodes, $Elements, ...), found '" + std::string(s) + "'");
    }
  }
  if (!m.has_nodes) throw r.error("end of file without a $Nodes section");
  if (!m.has_elements) throw r.error("end of file without an $Elements section");
  return m;
}

/// Refuses element types the mesh cannot hold, quadrangles without split_quads, and a file
/// without triangles.
void check_element_types(const RawMesh& m, const std::string& path, const LineReader& r) {
  for (const auto& [type, count] : m.other)
    throw MeshError(path + ": " + std::to_string(count) + " " + element_name(type) +
                    " (element type " + std::to_string(type) +
                    ") are not supported; expected 3-node triangles (type 2), 4-node "
                    "quadrangles (type 3, with geometry.split_quads: true), 2-node lines (type 1) "
                    "and points (type 15)");
  if (m.n_quads > 0 && !m.split_quads)
    throw MeshError(path + ":" + std::to_string(m.first_quad_line) + ": the file has " +
                    std::to_string(m.n_quads) +
                    " 4-node quadrangles (element type 3), which are not triangles; set "
                    "geometry.split_quads: true to split each into two triangles along its "
                    "shorter diagonal, or mesh with triangles only");
  if (m.triangles.empty())
    throw r.error("no 3-node triangles (element type 2) in the $Elements section");
}

/// A split quadrangle (a, b, c, d) was stored as (a, b, c), (a, c, d): use the diagonal b-d
/// instead, (a, b, d), (b, c, d), where it is the shorter one.
void use_shorter_diagonals(RawMesh& m, const std::string& path) {
  for (const auto& [first, d_tag] : m.quad_corner) {
    const auto node = [&](long long tag) -> const RawNode& {
      const auto it = m.node_index.find(tag);
      if (it == m.node_index.end())
        throw MeshError(path + ":" + std::to_string(m.triangle_line[first]) +
                        ": quadrangle refers to unknown node tag " + std::to_string(tag));
      return m.nodes[it->second];
    };
    const auto [a, b, c] = m.triangles[first];
    const auto len2 = [](const RawNode& p, const RawNode& q) {
      return (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y);
    };
    if (len2(node(b), node(d_tag)) < len2(node(a), node(c))) {
      m.triangles[first] = {a, b, d_tag};
      m.triangles[first + 1] = {b, c, d_tag};
    }
  }
}

/// The nodes triangles use, in file order and numbered from 0, with their triangles: `used`
/// maps a position in m.nodes to the mesh's index (-1: no triangle uses it). Refuses a mesh that
/// is not planar or not in metres.
Mesh used_nodes_and_triangles(RawMesh& m, const std::string& path, std::vector<int>& used,
                              detail::SourceLabels& labels) {
  used.assign(m.nodes.size(), -1);
  std::vector<std::array<int, 3>> tris(m.triangles.size());
  for (std::size_t e = 0; e < m.triangles.size(); ++e)
    for (int k = 0; k < 3; ++k) {
      const auto it = m.node_index.find(m.triangles[e][k]);
      if (it == m.node_index.end())
        throw MeshError(path + ":" + std::to_string(m.triangle_line[e]) +
                        ": triangle refers to unknown node tag " +
                        std::to_string(m.triangles[e][k]));
      tris[e][k] = it->second;
      used[it->second] = 0;
    }
  Mesh mesh;
  std::optional<RawNode> first;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    if (used[i] < 0) continue;
    const RawNode& n = m.nodes[i];
    if (!first) first = n;
    if (n.z != first->z) {
      std::ostringstream s;
      s.precision(17);
      s << path << ":" << n.line << ": node has z = " << n.z << " but the node on line "
        << first->line << " has z = " << first->z << "; expected a planar mesh (all z equal)";
      throw MeshError(s.str());
    }
    if (!(std::abs(n.x) <= 1e6 && std::abs(n.y) <= 1e6)) {
      std::ostringstream s;
      s.precision(6);
      s << path << ":" << n.line << ": node " << n.tag << " at (" << n.x << ", " << n.y
        << "); expected |x|, |y| <= 1e6 m (a mesh in metres: coordinates that large overflow "
           "the stiffness)";
      throw MeshError(s.str());
    }
    used[i] = mesh.n_points();
    mesh.points.push_back({n.x, n.y});
    labels.node_tag.push_back(n.tag);
  }
  for (auto& tri : tris)
    for (int& v : tri)
      v = used[v];
  mesh.triangles = std::move(tris);
  mesh.region = std::move(m.region);
  mesh.origin = "gmsh:" + path;
  mesh.node_tag = labels.node_tag;
  return mesh;
}

/// Physical line groups: the edges of their 2-node lines, by the mesh's node indices; and the
/// names of the physical surface groups (regions).
void add_groups(const RawMesh& m, const std::string& path, const std::vector<int>& used,
                Mesh& mesh) {
  std::map<int, std::size_t> group_of;
  for (const RawLine& l : m.lines) {
    std::array<int, 2> e{};
    for (int k = 0; k < 2; ++k) {
      const auto it = m.node_index.find(l.nodes[k]);
      if (it == m.node_index.end() || used[it->second] < 0)
        throw MeshError(
            path + ":" + std::to_string(l.line) + ": line of physical group " +
            std::to_string(l.physical) + " refers to node tag " + std::to_string(l.nodes[k]) +
            (it == m.node_index.end() ? ", which is unknown" : ", which no triangle uses"));
      e[k] = used[it->second];
    }
    auto [g, added] = group_of.emplace(l.physical, mesh.edge_groups.size());
    if (added) {
      const auto name = m.names.find({1, l.physical});
      mesh.edge_groups.push_back(
          {name != m.names.end() ? name->second : std::string(), l.physical, {}});
    }
    mesh.edge_groups[g->second].edges.push_back(e);
  }
  for (const auto& [key, name] : m.names)
    if (key.first == 2) mesh.region_names.push_back({key.second, name});
}

} // namespace

Mesh read_gmsh(const std::string& path, const GmshOptions& options) {
  LineReader r(path);
  RawMesh m = read_sections(r, options);
  check_element_types(m, path, r);
  use_shorter_diagonals(m, path);
  std::vector<int> used;
  detail::SourceLabels labels; // errors name the file's lines and node tags
  Mesh mesh = used_nodes_and_triangles(m, path, used, labels);
  add_groups(m, path, used, mesh);
  labels.triangle_line = std::move(m.triangle_line);
  detail::validate_and_orient(mesh, path, 1e-10, labels);
  detail::check_conforming(mesh, path, labels);
  return mesh;
}

} // namespace psm::mesh
