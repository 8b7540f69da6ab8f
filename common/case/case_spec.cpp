// The case loader: read the file, apply the overrides to the YAML tree, validate it against the
// schema (schema.cpp, schema_check.cpp), run the cross-field checks, fill a CaseSpec, and check
// every value of every sweep axis by loading the case with it.
#include "common/case/case_spec.h"

#include "common/case/scene.h"
#include "common/case/schema.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <yaml-cpp/yaml.h>

namespace psm::cases {
namespace fs = std::filesystem;

namespace {

constexpr double kMaxPlaneStrainNu = 0.4999;
constexpr const char* kPlaneStrainRange = "plane-strain needs -1 < nu <= 0.4999";
constexpr const char* kPlaneStressRange = "plane-stress needs -1 < nu < 1";

/// The most variants a case's sweeps may give (README: Sweeps).
constexpr double kMaxVariants = 10000;

std::string message(const std::string& file, const std::string& key, const std::string& value,
                    const std::string& problem) {
  std::string m = file + ": ";
  if (!key.empty()) m += key + (value.empty() ? "" : " = " + value) + ": ";
  return m + problem;
}

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r\n");
  return s.substr(begin, end - begin + 1);
}

bool starts_with_key(const std::string& key, const std::string& prefix) {
  return key.size() > prefix.size() && key.compare(0, prefix.size(), prefix) == 0 &&
         key[prefix.size()] == '.';
}

std::string override_source(const std::string& file, const Override& o) {
  return file + " (--set " + o.key + "=" + o.value + ")";
}

struct Source {
  std::string file;
  fs::path dir; ///< relative mesh files are resolved against it
  const Registries* registries;
};

/// Case files are small text files: refuse what YAML does not allow (C0 control characters
/// other than tab, newline and carriage return, NUL included) before yaml-cpp sees it; yaml-cpp
/// 0.7 hangs on some such input (found by the fuzz target, scripts/fuzz.sh).
void check_text(const std::string& text, const std::string& file) {
  constexpr std::size_t kMaxBytes = 1 << 20;
  if (text.size() > kMaxBytes)
    throw CaseError(file, "", "",
                    "the file is " + std::to_string(text.size()) +
                        " bytes; a case file has at most 1 MiB");
  // Valid UTF-8 only (YAML is Unicode; yaml-cpp 0.7 hangs on some invalid sequences).
  for (std::size_t i = 0, line_no = 1, col = 1; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const int n = c < 0x80           ? 0
                  : (c >> 5) == 0x6  ? 1
                  : (c >> 4) == 0xe  ? 2
                  : (c >> 3) == 0x1e ? 3
                                     : -1;
    bool ok = n >= 0 && i + n < text.size() + (n == 0 ? 1 : 0);
    for (int k = 1; ok && k <= n; ++k)
      ok = (static_cast<unsigned char>(text[i + k]) >> 6) == 0x2;
    if (ok && n == 1) ok = c >= 0xc2; // no overlong two-byte forms
    if (!ok)
      throw CaseError(file, "", "",
                      "line " + std::to_string(line_no) + ", column " + std::to_string(col) +
                          ": not valid UTF-8 (a case file is UTF-8 text)");
    if (c == '\n')
      ++line_no, col = 1;
    else
      ++col;
    i += 1 + n;
  }
  int line = 1, column = 1;
  for (const char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      throw CaseError(file, "", "",
                      "line " + std::to_string(line) + ", column " + std::to_string(column) +
                          ": control character " + hex + " is not allowed in a case file");
    }
    if (c == '\n')
      ++line, column = 1;
    else
      ++column;
  }
  // yaml-cpp 0.7 also hangs on a document whose first node, after any tag (!...) or anchor
  // (&...), starts with ',' (found by the fuzz target); YAML does not allow a plain scalar to
  // start with it, so say so here. Documents start at the top and after each "---".
  // ... and on a line starting with ',' after an empty block entry ("-\n,"): a case file never
  // needs a line that starts with ',', so none may.
  std::istringstream lines(text);
  int line_no = 0;
  for (std::string l; std::getline(lines, l);) {
    ++line_no;
    const std::size_t first = l.find_first_not_of(" \t\r");
    if (first != std::string::npos && l[first] == ',')
      throw CaseError(file, "", "",
                      "line " + std::to_string(line_no) + ", column " + std::to_string(first + 1) +
                          ": a line may not start with ',' (write lists as [a, b] on one line)");
  }
  std::vector<std::size_t> starts = {0};
  for (std::size_t p = text.find("\n---"); p != std::string::npos; p = text.find("\n---", p + 1))
    starts.push_back(p + 4);
  if (text.rfind("---", 0) == 0) starts[0] = 3;
  for (std::size_t p : starts) {
    const auto skip_blank = [&]() {
      while (p < text.size()) {
        if (text[p] == ' ' || text[p] == '\t' || text[p] == '\r' || text[p] == '\n')
          ++p;
        else if (text[p] == '#')
          p = std::min(text.find('\n', p), text.size());
        else
          break;
      }
    };
    skip_blank();
    while (p < text.size() && (text[p] == '!' || text[p] == '&')) { // node properties
      while (p < text.size() && !std::isspace(static_cast<unsigned char>(text[p])) &&
             text[p] != ',')
        ++p;
      skip_blank();
    }
    if (p < text.size() && text[p] == ',') {
      const std::size_t line_start = text.rfind('\n', p == 0 ? 0 : p - 1);
      const std::size_t col = line_start == std::string::npos ? p + 1 : p - line_start;
      const long n_line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(p), '\n');
      throw CaseError(file, "", "",
                      "line " + std::to_string(n_line) + ", column " + std::to_string(col) +
                          ": a YAML document cannot start with ','");
    }
  }
}

YAML::Node parse_text(const std::string& text, const std::string& file) {
  check_text(text, file);
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw CaseError(file, "", "",
                    "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ", column " +
                        std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (documents.size() > 1)
    throw CaseError(file, "", "",
                    "expected one YAML document, found " + std::to_string(documents.size()));
  if (documents.empty() || !documents[0].IsMap()) {
    const YAML::Node& top = documents.empty() ? YAML::Node() : documents[0];
    const std::string got = documents.empty() || top.IsNull() ? "the file is empty"
                            : top.IsSequence()                ? "got a list"
                                                              : "got a scalar";
    throw CaseError(file, "", "",
                    "the top level must be a map of keys (case, geometry, particles, ...), " + got);
  }
  return documents[0];
}

/// Sets the value at parts[i..] below `node`, creating declared maps that are absent.
template <class Fail>
void set_at(YAML::Node node, const std::vector<std::string>& parts, std::size_t i,
            const YAML::Node& value, const std::string& path, const Fail& fail) {
  const std::string& part = parts[i];
  const std::string here = path.empty() ? part : path + "." + part;
  const bool last = i + 1 == parts.size();
  if (node.IsSequence()) {
    const std::size_t index = std::stoul(part); // resolve() checked it is an index
    if (index >= node.size())
      fail("index " + part + " is past the end of " + path + " (" + std::to_string(node.size()) +
           (node.size() == 1 ? " item)" : " items)"));
    if (last) {
      node[index] = value;
      return;
    }
    set_at(node[index], parts, i + 1, value, here, fail);
    return;
  }
  if (!node.IsMap()) fail(path + " = " + schema::as_written(node) + " is not a map or a list");
  if (last) {
    node[part] = value;
    return;
  }
  const YAML::Node child = static_cast<const YAML::Node&>(node)[part];
  if (!child.IsDefined() || child.IsNull()) {
    if (schema::is_index(parts[i + 1]))
      fail("index " + parts[i + 1] + " is past the end of " + here + " (0 items)");
    node[part] = YAML::Node(YAML::NodeType::Map);
  }
  set_at(node[part], parts, i + 1, value, here, fail);
}

/// Applies one override to the raw tree; errors name the override.
void apply_override(YAML::Node root, const Override& o, const std::string& file) {
  const auto fail = [&](const std::string& problem) {
    throw CaseError(override_source(file, o), o.key, o.value, problem);
  };
  const auto parts = schema::split(o.key, '.');
  for (const auto& part : parts)
    if (part.empty()) fail("empty component in the dotted key");
  std::string problem;
  if (!schema::resolve(parts, problem)) fail(problem);
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    fail("YAML syntax error in the value at column " + std::to_string(e.mark.column + 1) + ": " +
         e.msg);
  }
  set_at(root, parts, 0, value, "", fail);
}

/// The value at a dotted path of the raw tree, as written ("" when absent).
std::string written(const YAML::Node& raw, const std::string& key) {
  YAML::Node node = raw; // a handle: reset() below rebinds it, raw is not modified
  for (const auto& part : schema::split(key, '.')) {
    const YAML::Node next = node.IsSequence()
                                ? static_cast<const YAML::Node&>(node)[std::stoul(part)]
                            : node.IsMap() ? static_cast<const YAML::Node&>(node)[part]
                                           : YAML::Node();
    if (!next.IsDefined()) return "";
    node.reset(next);
  }
  return schema::as_written(node);
}

double number(const YAML::Node& n) {
  return *schema::parse_double(n.Scalar());
}
long long whole(const YAML::Node& n) {
  return std::stoll(n.Scalar());
}
bool flag(const YAML::Node& n) {
  return n.Scalar() == "true";
}
/// A number-or-expression key: the number, or the expression's text (the number left 0).
void read_value(const YAML::Node& n, double& value, std::string& expression) {
  if (const std::optional<double> v = schema::parse_double(n.Scalar()))
    value = *v;
  else
    expression = n.Scalar();
}

/// The checks that involve more than one key. May resolve geometry.mesh_file in `norm`.
void check_cross(YAML::Node norm, const YAML::Node& raw, const Source& src) {
  // The value as written in the file (or the override); the canonical one where it is a default.
  const auto fail = [&](const std::string& key, const std::string& canonical,
                        const std::string& problem) {
    const std::string value = written(raw, key);
    throw CaseError(src.file, key, value.empty() ? canonical : value, problem);
  };
  const YAML::Node& n = norm;
  const YAML::Node m = n["material"];
  const double nu = number(m["poissons_ratio"]);
  const bool strain = m["plane_state"].Scalar() == "plane-strain";
  // Plane strain near nu = 0.5: the bulk modulus outgrows the shear modulus (kappa / mu > 5000
  // at 0.4999) and the stiffness is singular to working precision; the limit is where the
  // static solve still reproduces the apparent moduli to 1e-9.
  if (!(nu > -1.0 && (strain ? nu <= kMaxPlaneStrainNu : nu < 1.0)))
    fail("material.poissons_ratio", m["poissons_ratio"].Scalar(),
         std::string("out of range: ") + (strain ? kPlaneStrainRange : kPlaneStressRange) +
             " (the range in which the elasticity matrix D is positive definite" +
             (strain ? ", and not nearly incompressible)" : ")"));

  // The Poisson's ratios of the inclusions and regions, in the same range.
  for (const std::string list : {"inclusions", "regions"})
    for (std::size_t k = 0; k < n[list].size(); ++k) {
      const YAML::Node nu_k = n[list][k]["poissons_ratio"];
      if (nu_k.IsDefined() && !(number(nu_k) > -1.0 &&
                                (strain ? number(nu_k) <= kMaxPlaneStrainNu : number(nu_k) < 1.0)))
        fail(list + "." + std::to_string(k) + ".poissons_ratio", nu_k.Scalar(),
             std::string("out of range: ") + (strain ? kPlaneStrainRange : kPlaneStressRange));
    }
  const YAML::Node inclusions = n["inclusions"];
  if (inclusions.size() > 0 && n["model"]["features"].Scalar() != "elastic")
    fail("inclusions", "",
         "inclusions are for elastic scenes only (valid with model.features = "
         "elastic; here model.features = " +
             n["model"]["features"].Scalar() + ")");

  const YAML::Node g = n["geometry"];
  const std::string kind = g["type"].Scalar();
  const YAML::Node regions = n["regions"];
  if (g["split_quads"].Scalar() == "true" && kind != "gmsh")
    fail("geometry.split_quads", "true",
         "splits the quadrangles of a Gmsh file: valid with geometry.type = gmsh (here " + kind +
             ")");
  if (regions.size() > 0 && kind != "gmsh")
    fail("regions", "",
         "regions are Gmsh physical surface groups: valid with geometry.type = "
         "gmsh (here " +
             kind + "); use inclusions for circles");
  if (regions.size() > 0 && n["model"]["features"].Scalar() != "elastic")
    fail("regions", "",
         "regions are for elastic scenes only (valid with model.features = "
         "elastic; here model.features = " +
             n["model"]["features"].Scalar() + ")");
  if (kind == "dogbone") {
    if (!(number(g["gauge_width"]) < number(g["grip_width"])))
      fail("geometry.gauge_width", g["gauge_width"].Scalar(),
           "must be < geometry.grip_width = " + g["grip_width"].Scalar() + " for a dog-bone");
    if (!(number(g["gauge_length"]) < number(g["total_length"])))
      fail("geometry.gauge_length", g["gauge_length"].Scalar(),
           "must be < geometry.total_length = " + g["total_length"].Scalar() + " for a dog-bone");
  }
  if (kind == "gmsh") {
    const std::string file = g["mesh_file"].Scalar();
    if (file.empty())
      throw CaseError(src.file, "geometry.mesh_file", "", "must not be empty for type gmsh");
    std::error_code ec;
    fs::path path = fs::path(file).is_absolute() ? fs::path(file) : src.dir / file;
    path = fs::absolute(path, ec).lexically_normal();
    if (!fs::is_regular_file(path, ec))
      fail("geometry.mesh_file", file, "mesh file not found: " + path.string());
    norm["geometry"]["mesh_file"] = path.string();
  }

  const YAML::Node bcs = n["boundary_conditions"];
  bool controlled = false;
  for (std::size_t i = 0; i < bcs.size(); ++i) {
    const std::string key = "boundary_conditions." + std::to_string(i);
    const YAML::Node b = bcs[i];
    if (!b["ux"].IsDefined() && !b["uy"].IsDefined() && !b["vx"].IsDefined() &&
        !b["vy"].IsDefined())
      fail(key, "", "needs at least one of ux, uy, vx, vy (a prescribed displacement)");
    for (const std::string c : {"x", "y"})
      if (b["u" + c].IsDefined() && b["v" + c].IsDefined())
        fail(key + ".v" + c, b["v" + c].Scalar(),
             "conflicts with u" + c + ": a component is either fixed or controlled");
    controlled = controlled || b["vx"].IsDefined() || b["vy"].IsDefined();
  }
  const YAML::Node loading = n["loading"];
  if (controlled && !(number(loading["duration"]) > 0.0))
    fail("loading.duration", loading["duration"].Scalar(),
         "must be > 0 where a boundary condition has vx or vy (displacement control)");
  const std::string method = n["solver"]["method"].Scalar();
  const std::string features = n["model"]["features"].Scalar();
  if (controlled && method == "static")
    fail("solver.method", "static",
         "a boundary condition with vx or vy (displacement control) is solved by a "
         "driver (valid with vx/vy: auto, explicit, event-driven)");
  const YAML::Node loads = n["loads"];
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const std::string key = "loads." + std::to_string(i);
    const YAML::Node l = loads[i];
    std::vector<std::string> given;
    for (const char* k : {"traction", "pressure", "force", "body_force"})
      if (l[k].IsDefined()) given.push_back(k);
    if (given.size() != 1)
      fail(key, "",
           given.empty() ? "needs one of traction, pressure, force, body_force"
                         : "has " + schema::join(given, " and ") +
                               ": expected exactly one of traction, pressure, force, body_force "
                               "(write two loads for two)");
    const std::string on = l["on"].IsDefined() ? l["on"].Scalar() : "";
    if (given[0] == "body_force" && !on.empty())
      fail(key + ".on", on, "a body_force acts on the whole domain: remove on");
    if (given[0] != "body_force" && on.empty())
      fail(key + ".on", "", "missing required key: which boundary edges, or point for a force");
    if (given[0] == "force" && on != "point")
      fail(key + ".on", on, "a force acts on one particle: expected on: point with point: [x, y]");
    const bool corner =
        on == "bottom-left" || on == "bottom-right" || on == "top-left" || on == "top-right";
    if ((given[0] == "traction" || given[0] == "pressure") && (on == "point" || corner))
      fail(key + ".on", on,
           "a " + given[0] +
               " acts on boundary edges: expected a side, a curve or a group "
               "(for a single particle use force with on: point)");
  }
  if (features == "failure" && method == "static")
    fail("solver.method", "static",
         "a failure scene is solved by a driver (valid with model.features = failure: auto, "
         "explicit, event-driven)");
  if (method == "event-driven" && features != "failure")
    fail("solver.method", method,
         "drives a failure scene: needs model.features = failure (valid with model.features = " +
             features + ": auto, static, explicit)");
  if (method == "event-driven" && !controlled)
    fail("solver.method", method,
         "needs displacement control: a boundary condition with vx or vy (the load factor "
         "scales it)");
  if (n["model"]["particle_stress"].Scalar() != "cst-average" &&
      n["model"]["criterion"].Scalar() != "particle-stress")
    fail("model.particle_stress", n["model"]["particle_stress"].Scalar(),
         "is read by the particle-stress criterion only (model.criterion = " +
             n["model"]["criterion"].Scalar() + "); leave it at cst-average");
  const std::string fem_failure = n["fem"]["failure_model"].Scalar();
  if (n["model"]["features"].Scalar() == "elastic" && fem_failure != "auto" &&
      fem_failure != "none")
    fail("fem.failure_model", fem_failure,
         "needs model.features = failure (valid with model.features = elastic: auto, none)");
  if (n["fem"]["degree"].Scalar() != "1") {
    const std::string degree = n["fem"]["degree"].Scalar();
    if (n["model"]["features"].Scalar() != "elastic")
      fail("fem.degree", degree,
           "degree 2 and 3 are for elastic scenes (here model.features = " +
               n["model"]["features"].Scalar() + "; valid: 1)");
    if (n["outputs"]["curve"].Scalar() != "none")
      fail("fem.degree", degree,
           "a force-displacement curve (outputs.curve) is measured at the particles, and an "
           "element of degree 2 or 3 carries reactions between them too (valid with a curve: 1)");
  }
  if (n["outputs"]["curve"].Scalar() != "none" && !controlled && n["loads"].size() == 0)
    fail("outputs.curve", n["outputs"]["curve"].Scalar(),
         "a curve needs a loading: a boundary condition with vx/vy, or a load");
}

std::vector<CurveSpec> curves(const YAML::Node& list) {
  std::vector<CurveSpec> out;
  for (const auto& item : list) {
    CurveSpec c;
    c.type = item["type"].Scalar();
    c.name = item["name"].Scalar();
    if (c.type == "segment") {
      c.from_x = number(item["from"][0]), c.from_y = number(item["from"][1]);
      c.to_x = number(item["to"][0]), c.to_y = number(item["to"][1]);
    } else {
      c.center_x = number(item["center"][0]), c.center_y = number(item["center"][1]);
      c.radius = number(item["radius"]);
      c.angle_begin = number(item["angles"][0]), c.angle_end = number(item["angles"][1]);
    }
    out.push_back(std::move(c));
  }
  return out;
}

Selector selector(const YAML::Node& item) {
  Selector s;
  s.where = item["on"].IsDefined() ? item["on"].Scalar() : "";
  if (s.where == "point") {
    s.x = number(item["point"][0]);
    s.y = number(item["point"][1]);
  }
  return s;
}

CaseSpec fill(const YAML::Node& n) {
  CaseSpec spec;
  spec.name = n["case"].Scalar();
  spec.description = n["description"].Scalar();
  spec.expected = n["expected"].Scalar();

  const YAML::Node g = n["geometry"];
  const std::string kind = g["type"].Scalar();
  spec.geometry.kind = kind == "dogbone"  ? Geometry::Kind::dogbone
                       : kind == "gmsh"   ? Geometry::Kind::gmsh
                       : kind == "domain" ? Geometry::Kind::domain
                       : kind == "disc"   ? Geometry::Kind::disc
                                          : Geometry::Kind::rectangle;
  spec.geometry.split_quads = flag(g["split_quads"]);
  if (kind == "disc") {
    spec.geometry.center_x = number(g["center"][0]);
    spec.geometry.center_y = number(g["center"][1]);
    spec.geometry.radius = number(g["radius"]);
  }
  if (kind == "domain") {
    spec.geometry.outer = curves(g["outer"]);
    for (const auto& item : g["holes"]) {
      HoleSpec h;
      h.type = item["type"].Scalar();
      h.name = item["name"].Scalar();
      if (h.type == "circle") {
        h.center_x = number(item["center"][0]);
        h.center_y = number(item["center"][1]);
        h.radius = number(item["radius"]);
      } else if (h.type == "polygon") {
        for (const auto& p : item["points"])
          h.points.emplace_back(number(p[0]), number(p[1]));
      } else {
        h.curves = curves(item["curves"]);
      }
      spec.geometry.holes.push_back(std::move(h));
    }
  }
  spec.geometry.width = number(g["width"]);
  spec.geometry.height = number(g["height"]);
  spec.geometry.total_length = number(g["total_length"]);
  spec.geometry.grip_width = number(g["grip_width"]);
  spec.geometry.gauge_width = number(g["gauge_width"]);
  spec.geometry.gauge_length = number(g["gauge_length"]);
  spec.geometry.fillet_radius = number(g["fillet_radius"]);
  spec.geometry.mesh_file = g["mesh_file"].Scalar();
  spec.geometry.thickness = number(g["thickness"]);

  const YAML::Node p = n["particles"];
  spec.particles.distribution = p["distribution"].Scalar();
  spec.particles.spacing = number(p["spacing"]);
  spec.particles.seed = static_cast<std::uint64_t>(whole(p["seed"]));
  spec.particles.renumbering = p["renumbering"].Scalar();

  const YAML::Node m = n["material"];
  spec.material.density = number(m["density"]);
  spec.material.youngs_modulus = number(m["youngs_modulus"]);
  spec.material.poissons_ratio = number(m["poissons_ratio"]);
  spec.material.plane_state = m["plane_state"].Scalar() == "plane-stress"
                                  ? PlaneState::plane_stress
                                  : PlaneState::plane_strain;
  spec.material.tensile_strength = number(m["tensile_strength"]);
  spec.material.cohesion = number(m["cohesion"]);
  spec.material.friction_angle = number(m["friction_angle"]);
  spec.material.flow_rule = m["flow_rule"].Scalar();
  spec.material.dilation_angle = number(m["dilation_angle"]);
  spec.material.sliding_friction_angle = number(m["sliding_friction_angle"]);
  spec.material.tensile_fracture_energy = number(m["tensile_fracture_energy"]);
  spec.material.shear_fracture_energy = number(m["shear_fracture_energy"]);

  for (const auto& item : n["inclusions"]) {
    Inclusion inc;
    inc.center_x = number(item["center"][0]);
    inc.center_y = number(item["center"][1]);
    inc.radius = number(item["radius"]);
    inc.youngs_modulus = number(item["youngs_modulus"]);
    inc.has_poissons_ratio = item["poissons_ratio"].IsDefined();
    if (inc.has_poissons_ratio) inc.poissons_ratio = number(item["poissons_ratio"]);
    inc.has_density = item["density"].IsDefined();
    if (inc.has_density) inc.density = number(item["density"]);
    spec.inclusions.push_back(inc);
  }

  for (const auto& item : n["regions"]) {
    RegionMaterial r;
    r.group = item["group"].Scalar();
    r.youngs_modulus = number(item["youngs_modulus"]);
    r.has_poissons_ratio = item["poissons_ratio"].IsDefined();
    if (r.has_poissons_ratio) r.poissons_ratio = number(item["poissons_ratio"]);
    r.has_density = item["density"].IsDefined();
    if (r.has_density) r.density = number(item["density"]);
    spec.regions.push_back(r);
  }

  spec.model.calibration = n["model"]["calibration"].Scalar();
  spec.model.features = n["model"]["features"].Scalar();
  spec.model.criterion = n["model"]["criterion"].Scalar();
  spec.model.particle_stress = n["model"]["particle_stress"].Scalar();

  for (const auto& item : n["boundary_conditions"]) {
    BoundaryCondition bc;
    bc.on = selector(item);
    bc.has_ux = item["ux"].IsDefined();
    bc.has_uy = item["uy"].IsDefined();
    if (bc.has_ux) read_value(item["ux"], bc.ux, bc.ux_expression);
    if (bc.has_uy) read_value(item["uy"], bc.uy, bc.uy_expression);
    bc.has_vx = item["vx"].IsDefined();
    bc.has_vy = item["vy"].IsDefined();
    if (bc.has_vx) bc.vx = number(item["vx"]);
    if (bc.has_vy) bc.vy = number(item["vy"]);
    spec.boundary_conditions.push_back(bc);
  }
  for (const auto& item : n["loads"]) {
    Load load;
    load.on = selector(item);
    if (item["traction"].IsDefined()) {
      read_value(item["traction"][0], load.traction_x, load.expression_x);
      read_value(item["traction"][1], load.traction_y, load.expression_y);
    } else if (item["pressure"].IsDefined()) {
      load.kind = Load::Kind::pressure;
      read_value(item["pressure"], load.pressure, load.expression_x);
    } else if (item["force"].IsDefined()) {
      load.kind = Load::Kind::force;
      load.force_x = number(item["force"][0]);
      load.force_y = number(item["force"][1]);
    } else {
      load.kind = Load::Kind::body_force;
      read_value(item["body_force"][0], load.body_x, load.expression_x);
      read_value(item["body_force"][1], load.body_y, load.expression_y);
    }
    spec.loads.push_back(load);
  }

  const YAML::Node l = n["loading"];
  spec.loading.duration = number(l["duration"]);
  spec.loading.increments = static_cast<long>(whole(l["increments"]));
  spec.loading.stop_after_drop = number(l["stop_after_drop"]);
  spec.loading.hold_tolerance = number(l["hold_tolerance"]);
  spec.loading.force_window = number(l["force_window"]);
  spec.loading.rate_control = l["rate_control"].Scalar();
  spec.loading.servo_tolerance = number(l["servo_tolerance"]);

  const YAML::Node s = n["solver"];
  spec.solver.method = s["method"].Scalar();
  spec.solver.force_kernel = s["force_kernel"].Scalar();
  spec.solver.threads = static_cast<int>(whole(s["threads"]));
  spec.solver.memory_limit = number(s["memory_limit"]);
  const YAML::Node x = s["explicit"];
  ExplicitSettings& e = spec.solver.explicit_settings;
  e.damping = x["damping"].Scalar();
  e.damping_coefficient = number(x["damping_coefficient"]);
  e.time_step_safety = number(x["time_step_safety"]);
  e.time_step = number(x["time_step"]);
  e.max_steps = static_cast<long>(whole(x["max_steps"]));
  e.tolerance = number(x["tolerance"]);
  e.check_interval = static_cast<long>(whole(x["check_interval"]));
  const YAML::Node ed = s["event_driven"];
  EventDrivenSettings& ev = spec.solver.event_driven;
  ev.max_events = static_cast<long>(whole(ed["max_events"]));
  ev.refactor_interval = static_cast<long>(whole(ed["refactor_interval"]));
  ev.pair_tolerance = number(ed["pair_tolerance"]);
  ev.max_pair_iterations = static_cast<long>(whole(ed["max_pair_iterations"]));

  const YAML::Node fem = n["fem"];
  FemSettings& f = spec.fem;
  f.failure_model = fem["failure_model"].Scalar();
  f.linear_solver = fem["linear_solver"].Scalar();
  f.direct_max_dofs = static_cast<long>(whole(fem["direct_max_dofs"]));
  f.solver_tolerance = number(fem["solver_tolerance"]);
  f.newton_tolerance = number(fem["newton_tolerance"]);
  f.max_newton_iterations = static_cast<long>(whole(fem["max_newton_iterations"]));
  f.max_cutbacks = static_cast<long>(whole(fem["max_cutbacks"]));
  f.cohesion_softening_modulus = number(fem["cohesion_softening_modulus"]);
  f.tensile_softening_modulus = number(fem["tensile_softening_modulus"]);
  f.sla_teeth = static_cast<long>(whole(fem["sla_teeth"]));
  f.sla_max_events = static_cast<long>(whole(fem["sla_max_events"]));
  f.degree = static_cast<long>(whole(fem["degree"]));

  const YAML::Node o = n["outputs"];
  spec.outputs.apparent_moduli = flag(o["apparent_moduli"]);
  spec.outputs.cst_comparison = flag(o["cst_comparison"]);
  spec.outputs.fields = flag(o["fields"]);
  spec.outputs.curve = o["curve"].Scalar();
  spec.outputs.curve_points = static_cast<long>(whole(o["curve_points"]));
  for (const auto& item : o["probes"]) {
    Probe p;
    p.name = item["name"].Scalar();
    p.on = selector(item);
    p.component = item["component"].Scalar();
    if (p.component == "radial") {
      p.center_x = number(item["center"][0]);
      p.center_y = number(item["center"][1]);
    }
    spec.outputs.probes.push_back(std::move(p));
  }

  const YAML::Node ex = n["exact"];
  if (ex["ux"].IsDefined()) {
    spec.exact.ux = ex["ux"].Scalar(), spec.exact.uy = ex["uy"].Scalar();
    spec.exact.sxx = ex["sxx"].Scalar(), spec.exact.syy = ex["syy"].Scalar();
    spec.exact.sxy = ex["sxy"].Scalar();
  }
  spec.exact.has_stress_point = ex["stress_point"].IsDefined();
  if (spec.exact.has_stress_point) {
    spec.exact.point_x = number(ex["stress_point"][0]);
    spec.exact.point_y = number(ex["stress_point"][1]);
  }
  spec.exact.stress_component = ex["stress_component"].Scalar();

  for (const auto& sweep : n["sweeps"]) {
    Sweep sw;
    for (const auto& axis : sweep) {
      std::vector<std::string> values;
      for (const auto& v : axis.second)
        values.push_back(schema::as_written(v));
      sw.axes.emplace_back(axis.first.Scalar(), std::move(values));
    }
    spec.sweeps.push_back(std::move(sw));
  }
  return spec;
}

CaseSpec build(const YAML::Node& raw, const Source& src, bool check_sweeps);

/// Every value of every sweep axis must itself give a valid case (the base with that override).
void check_sweep_values(const CaseSpec& spec, const YAML::Node& raw, const Source& src) {
  for (std::size_t i = 0; i < spec.sweeps.size(); ++i) {
    for (const auto& [key, values] : spec.sweeps[i].axes) {
      for (const auto& value : values) {
        try {
          YAML::Node copy = YAML::Clone(raw);
          copy.remove("sweeps");
          apply_override(copy, Override{key, value}, src.file);
          build(copy, src, false);
        } catch (const CaseError& e) {
          const std::string inner =
              e.key() == key ? "" : e.key() + (e.value().empty() ? "" : " = " + e.value()) + ": ";
          throw CaseError(src.file, "sweeps." + std::to_string(i) + "." + key, value,
                          inner + e.problem());
        }
      }
    }
  }
}

CaseSpec build(const YAML::Node& raw, const Source& src, bool check_sweeps) {
  YAML::Node norm = schema::validate(raw, schema::Context{src.file, src.registries});
  check_cross(norm, raw, src);
  const std::vector<std::pair<std::string, double>> constants =
      schema::check_expressions(norm, src.file);
  CaseSpec spec = fill(norm);
  spec.file = src.file;
  spec.constants = constants;
  check_scene(spec);
  if (check_sweeps) {
    // The number of variants, before any is made (each is a run and a folder).
    double n_variants = 0.0;
    for (const Sweep& sweep : spec.sweeps) {
      double product = 1.0;
      for (const auto& axis : sweep.axes)
        product *= static_cast<double>(axis.second.size());
      n_variants += product;
    }
    if (n_variants > kMaxVariants)
      throw CaseError(src.file, "sweeps", schema::format_double(n_variants) + " variants",
                      "too many variants: at most " + schema::format_double(kMaxVariants) +
                          " (the product of each sweep's axis lengths, summed over the sweeps); "
                          "split the case or shorten its axes");
    check_sweep_values(spec, raw, src);
  }
  spec.effective_yaml = schema::emit(norm);
  return spec;
}

CaseSpec load(const std::string& text, const std::string& file, const fs::path& dir,
              const std::vector<Override>& overrides, const Registries& registries) {
  YAML::Node raw = parse_text(text, file);
  for (const auto& o : overrides)
    apply_override(raw, o, file);
  try {
    return build(raw, Source{file, dir, &registries}, true);
  } catch (const CaseError& e) {
    // An error at (or inside, or above) an overridden key is the override's.
    for (auto o = overrides.rbegin(); o != overrides.rend(); ++o)
      if (e.key() == o->key || starts_with_key(e.key(), o->key) || starts_with_key(o->key, e.key()))
        throw CaseError(override_source(file, *o), e.key(), e.value(), e.problem());
    throw;
  }
}

} // namespace

const std::vector<std::string>& builtin_selectors() {
  static const std::vector<std::string> names = {"bottom",   "top",         "left",
                                                 "right",    "bottom-left", "bottom-right",
                                                 "top-left", "top-right",   "point"};
  return names;
}

CaseError::CaseError(std::string file, std::string key, std::string value, std::string problem)
    : std::runtime_error(message(file, key, value, problem)), file_(std::move(file)),
      key_(std::move(key)), value_(std::move(value)), problem_(std::move(problem)) {}

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw CaseError("--set", "", "",
                    "'" + text + "' is not key=value (e.g. material.poissons_ratio=0.3)");
  Override o{trim(text.substr(0, eq)), trim(text.substr(eq + 1))};
  if (o.key.empty())
    throw CaseError("--set", "", "",
                    "'" + text +
                        "' has an empty key: expected key=value (e.g. "
                        "material.poissons_ratio=0.3)");
  for (const auto& part : schema::split(o.key, '.'))
    if (part.empty()) throw CaseError("--set", o.key, o.value, "empty component in the dotted key");
  return o;
}

CaseSpec load_case(const std::string& path, const std::vector<Override>& overrides,
                   const Registries& registries) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw CaseError(path, "", "", "cannot open the case file: no such file");
  if (fs::is_directory(path, ec))
    throw CaseError(path, "", "", "cannot open the case file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw CaseError(path, "", "",
                    std::string("cannot read the case file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw CaseError(path, "", "", "cannot read the case file: read error");
  return load(text.str(), path, fs::path(path).parent_path(), overrides, registries);
}

CaseSpec load_case_from_string(const std::string& yaml_text, const std::string& file,
                               const std::vector<Override>& overrides,
                               const Registries& registries) {
  return load(yaml_text, file, fs::path(file).parent_path(), overrides, registries);
}

std::vector<Variant> expand_sweeps(const CaseSpec& spec) {
  if (spec.sweeps.empty()) return {Variant{"base", {}}};
  std::vector<Variant> variants;
  for (const auto& sweep : spec.sweeps) {
    std::size_t n_variants = 1;
    for (const auto& axis : sweep.axes)
      n_variants *= axis.second.size();
    // An axis is labelled by its key's last component, or by the whole dotted key where two
    // axes of the sweep end in the same component (loads.0.traction, loads.1.traction).
    std::vector<std::string> label;
    for (const auto& axis : sweep.axes) {
      const auto dot = axis.first.rfind('.');
      label.push_back(dot == std::string::npos ? axis.first : axis.first.substr(dot + 1));
    }
    std::vector<std::string> unique = label;
    for (std::size_t a = 0; a < label.size(); ++a)
      if (std::count(label.begin(), label.end(), label[a]) > 1) unique[a] = sweep.axes[a].first;
    label = unique;
    for (std::size_t v = 0; v < n_variants; ++v) {
      std::vector<std::size_t> digit(sweep.axes.size());
      std::size_t rest = v;
      for (std::size_t a = sweep.axes.size(); a-- > 0;) { // last axis fastest
        digit[a] = rest % sweep.axes[a].second.size();
        rest /= sweep.axes[a].second.size();
      }
      Variant variant;
      for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
        const auto& [key, values] = sweep.axes[a];
        const std::string& value = values[digit[a]];
        variant.id += (a > 0 ? "," : "") + label[a] + "=" + value;
        variant.overrides.push_back(Override{key, value});
      }
      variants.push_back(std::move(variant));
    }
  }
  // Two sweeps may give the same id (the same overrides): the later one says which sweep it is.
  for (std::size_t v = 0, sweep = 0, end = 0; v < variants.size(); ++v) {
    while (v >= end) {
      std::size_t product = 1;
      for (const auto& axis : spec.sweeps[sweep].axes)
        product *= axis.second.size();
      end += product, ++sweep;
    }
    for (std::size_t w = 0; w < v; ++w)
      if (variants[w].id == variants[v].id) {
        variants[v].id += ",sweep=" + std::to_string(sweep - 1);
        break;
      }
  }
  return variants;
}

std::string describe_schema() {
  return schema::describe(nullptr);
}
std::string describe_schema(const Registries& registries) {
  return schema::describe(&registries);
}

double apparent_youngs_modulus(const Material& m) {
  const double nu = m.poissons_ratio;
  return m.plane_state == PlaneState::plane_strain ? m.youngs_modulus / (1.0 - nu * nu)
                                                   : m.youngs_modulus;
}

Material material_of_region(const CaseSpec& spec, int region) {
  if (region == 0) return spec.material;
  const int n_inclusions = static_cast<int>(spec.inclusions.size());
  if (region < 0 || region > n_inclusions + static_cast<int>(spec.regions.size()))
    throw CaseError(spec.file, "inclusions", std::to_string(spec.inclusions.size()) + " given",
                    "the mesh has region " + std::to_string(region) +
                        "; valid regions: 0 (the matrix) to the number of inclusions and regions");
  Material m = spec.material;
  if (region <= n_inclusions) {
    const Inclusion& inc = spec.inclusions[region - 1];
    m.youngs_modulus = inc.youngs_modulus;
    if (inc.has_poissons_ratio) m.poissons_ratio = inc.poissons_ratio;
    if (inc.has_density) m.density = inc.density;
    return m;
  }
  const RegionMaterial& r = spec.regions[region - n_inclusions - 1];
  m.youngs_modulus = r.youngs_modulus;
  if (r.has_poissons_ratio) m.poissons_ratio = r.poissons_ratio;
  if (r.has_density) m.density = r.density;
  return m;
}

std::vector<Material> region_materials(const CaseSpec& spec) {
  std::vector<Material> m;
  const int n = static_cast<int>(spec.inclusions.size() + spec.regions.size());
  for (int r = 0; r <= n; ++r)
    m.push_back(material_of_region(spec, r));
  return m;
}

double apparent_poissons_ratio(const Material& m) {
  const double nu = m.poissons_ratio;
  return m.plane_state == PlaneState::plane_strain ? nu / (1.0 - nu) : nu;
}

std::string to_string(PlaneState s) {
  return s == PlaneState::plane_strain ? "plane-strain" : "plane-stress";
}

} // namespace psm::cases
