#include "adapters/lammps/src/network.h"

#include "common/cases/scene.h"
#include "solver/model/calibration.h"
#include "solver/model/elasticity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace psm::lammps {

namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void refuse(const cases::CaseSpec& spec, const std::string& key, const std::string& value,
            const std::string& problem) {
  throw cases::CaseError(spec.file, key, value,
                         problem + " (the LAMMPS adapter models a static "
                                   "elastic scene: docs/solver-contract.md)");
}

} // namespace

Network build_network(const cases::CaseSpec& spec, const mesh::Mesh& mesh) {
  if (spec.model.features != model::Features::elastic)
    refuse(spec, "model.features", std::string(model::name_of(spec.model.features)),
           "not supported: valid: elastic");
  if (spec.model.calibration != "dem-normal")
    refuse(spec, "model.calibration", spec.model.calibration,
           "not supported: harmonic bonds are central springs; valid: dem-normal");
  if (spec.outputs.cst_comparison)
    refuse(spec, "outputs.cst_comparison", "true", "not supported: valid: false");
  if (spec.outputs.curve != "none")
    refuse(spec, "outputs.curve", spec.outputs.curve, "not supported: valid: none");
  const model::Constraints c = cases::build_constraints(spec, mesh);
  cases::check_rigid_modes(spec, mesh, c);
  for (double v : c.velocities)
    if (v != 0.0)
      refuse(spec, "boundary_conditions", "vx/vy",
             "displacement control is not supported: valid: ux, uy (a static solve)");
  Network net;
  const int n = mesh.n_points();
  net.reference = mesh.points;
  net.prescribed.assign(2 * n, 0.0);
  std::vector<char> held(2 * n, 0);
  for (size_t i = 0; i < c.dofs.size(); ++i) {
    held[c.dofs[i]] = 1;
    net.prescribed[c.dofs[i]] = c.values[i];
  }
  net.type.resize(n);
  for (int i = 0; i < n; ++i)
    net.type[i] =
        held[2 * i] ? (held[2 * i + 1] ? kHoldXY : kHoldX) : (held[2 * i + 1] ? kHoldY : kFree);
  net.force = cases::build_load_vector(spec, mesh);
  // The springs of psm's dem-normal calibration, triangle by triangle, summed per edge.
  std::map<std::pair<int, int>, double> k_of_edge;
  for (int t = 0; t < mesh.n_triangles(); ++t) {
    const std::array<int, 3>& tri = mesh.triangles[t];
    const solver::Corners x = {mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]};
    const solver::Elasticity d =
        solver::make_elasticity(cases::material_of_region(spec, mesh.region[t]));
    const solver::TriangleSprings s = solver::calibrate_dem_normal(x, d, spec.geometry.thickness);
    for (int i = 0; i < 3; ++i) {
      const int a = tri[i], b = tri[(i + 1) % 3];
      k_of_edge[{std::min(a, b), std::max(a, b)}] += s.pair[i].kn; // pair i is edge (i, i+1)
    }
  }
  for (const auto& [edge, k] : k_of_edge) {
    const mesh::Point& pa = mesh.points[edge.first];
    const mesh::Point& pb = mesh.points[edge.second];
    if (!(k > 0.0))
      refuse(spec, "material", num(k),
             "bond " + std::to_string(edge.first) + "-" + std::to_string(edge.second) +
                 " has no positive stiffness");
    net.bonds.push_back({edge.first, edge.second, k, std::hypot(pb.x - pa.x, pb.y - pa.y)});
  }
  return net;
}

std::string data_file(const Network& net, const std::string& title) {
  const int n = static_cast<int>(net.reference.size());
  double x0 = net.reference[0].x, x1 = x0, y0 = net.reference[0].y, y1 = y0;
  for (const mesh::Point& p : net.reference) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const double margin = 0.5 * std::max(x1 - x0, y1 - y0); // atoms stay well inside (fixed box)
  std::ostringstream o;
  o << "LAMMPS data file: " << title << " (psm_lammps, docs/solver-contract.md)\n\n"
    << n << " atoms\n"
    << net.bonds.size() << " bonds\n4 atom types\n"
    << net.bonds.size() << " bond types\n\n"
    << num(x0 - margin) << " " << num(x1 + margin) << " xlo xhi\n"
    << num(y0 - margin) << " " << num(y1 + margin) << " ylo yhi\n"
    << "-0.5 0.5 zlo zhi\n\n"
    << "Masses\n\n1 1\n2 1\n3 1\n4 1\n\n"
    << "Bond Coeffs # harmonic\n\n";
  for (size_t b = 0; b < net.bonds.size(); ++b) // E = K (r - r0)^2 = k/2 (r - r0)^2
    o << b + 1 << " " << num(0.5 * net.bonds[b].k) << " " << num(net.bonds[b].r0) << "\n";
  o << "\nAtoms # bond\n\n";
  for (int i = 0; i < n; ++i) // a held component starts at its prescribed displacement
    o << i + 1 << " 1 " << net.type[i] << " " << num(net.reference[i].x + net.prescribed[2 * i])
      << " " << num(net.reference[i].y + net.prescribed[2 * i + 1]) << " 0\n";
  o << "\nBonds\n\n";
  for (size_t b = 0; b < net.bonds.size(); ++b)
    o << b + 1 << " " << b + 1 << " " << net.bonds[b].a + 1 << " " << net.bonds[b].b + 1 << "\n";
  o << "\nForces\n\n"; // fix property/atom d_fx d_fy d_x0 d_y0
  for (int i = 0; i < n; ++i)
    o << i + 1 << " " << num(net.force[2 * i]) << " " << num(net.force[2 * i + 1]) << " "
      << num(net.reference[i].x) << " " << num(net.reference[i].y) << "\n";
  return o.str();
}

MinimizeSettings default_settings(const Network& net) {
  double f2 = 0.0;
  for (double f : net.force)
    f2 += f * f;
  MinimizeSettings s;
  s.force_tolerance = 1e-6 * std::sqrt(f2); // docs/solver-contract.md: the minimiser tolerance
  s.max_iterations = 200000;
  s.max_evaluations = 400000;
  return s;
}

std::string input_script(const Network& net, const MinimizeSettings& s,
                         const std::string& data_path, const std::string& dump_path) {
  double r_min = net.bonds.empty() ? 1.0 : net.bonds[0].r0, r_max = 0.0;
  for (const Bond& b : net.bonds)
    r_min = std::min(r_min, b.r0), r_max = std::max(r_max, b.r0);
  std::ostringstream o;
  o << "# psm_lammps: a static elastic scene as a bonded network (docs/solver-contract.md)\n"
    << "units si\ndimension 2\nboundary f f p\natom_style bond\natom_modify map array\n"
    << "bond_style harmonic\n"
    << "fix props all property/atom d_fx d_fy d_x0 d_y0\n"
    << "read_data \"" << data_path << "\" fix props NULL Forces\n"
    << "comm_modify cutoff " << num(2.0 * r_max) << "\n"
    << "compute f all property/atom d_fx d_fy d_x0 d_y0\n"
    << "variable fx atom c_f[1]\nvariable fy atom c_f[2]\n"
    // the loads' potential energy -f.(x - x0), measured from the reference: well scaled
    << "variable e atom -(c_f[1]*(x-c_f[3])+c_f[2]*(y-c_f[4]))\n"
    << "fix load all addforce v_fx v_fy 0.0 energy v_e\nfix_modify load energy yes\n"
    // after the loads (fixes act in the order defined): a held component has zero force
    << "group hold_x type 2 4\ngroup hold_y type 3 4\n"
    << "fix hold_x hold_x setforce 0.0 NULL NULL\nfix hold_y hold_y setforce NULL 0.0 NULL\n"
    << "thermo_style custom step pe fnorm fmax\nthermo 1000\n"
    << "min_style cg\nmin_modify line forcezero dmax " << num(0.1 * r_min) << "\n"
    << "minimize 0.0 " << num(s.force_tolerance) << " " << s.max_iterations << " "
    << s.max_evaluations << "\n"
    << "write_dump all custom \"" << dump_path << "\" id x y modify format float %.17g\n";
  return o.str();
}

std::vector<double> read_displacements(const std::string& dump_path, const Network& net) {
  std::ifstream in(dump_path);
  if (!in) throw std::runtime_error(dump_path + ": cannot be read (LAMMPS wrote no dump)");
  const int n = static_cast<int>(net.reference.size());
  std::vector<double> u(2 * n, 0.0);
  std::vector<char> seen(n, 0);
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  if (line != "ITEM: ATOMS id x y")
    throw std::runtime_error(dump_path + ": no 'ITEM: ATOMS id x y' section");
  int n_seen = 0;
  for (long row = 1; std::getline(in, line); ++row) {
    std::istringstream s(line);
    long id = 0;
    double x = 0.0, y = 0.0;
    if (!(s >> id >> x >> y) || id < 1 || id > n || seen[id - 1] || !std::isfinite(x) ||
        !std::isfinite(y))
      throw std::runtime_error(dump_path + ": atom row " + std::to_string(row) + " '" + line +
                               "': expected 'id x y' with a new id from 1 to " + std::to_string(n) +
                               " and finite positions");
    seen[id - 1] = 1, ++n_seen;
    u[2 * (id - 1)] = x - net.reference[id - 1].x;
    u[2 * (id - 1) + 1] = y - net.reference[id - 1].y;
  }
  if (n_seen != n)
    throw std::runtime_error(dump_path + ": " + std::to_string(n_seen) + " atoms, expected " +
                             std::to_string(n));
  return u;
}

MinimizeReport read_log(const std::string& log_path) {
  std::ifstream in(log_path);
  if (!in) throw std::runtime_error(log_path + ": cannot be read (LAMMPS wrote no log)");
  MinimizeReport r;
  const auto after = [](const std::string& line, const std::string& head) {
    return line.substr(line.find(head) + head.size());
  };
  for (std::string line; std::getline(in, line);) {
    if (r.version.empty() && line.rfind("LAMMPS (", 0) == 0) r.version = line;
    if (line.find("Stopping criterion = ") != std::string::npos)
      r.stopping_criterion = after(line, "Stopping criterion = ");
    if (line.find("Iterations, force evaluations = ") != std::string::npos) {
      std::istringstream s(after(line, "Iterations, force evaluations = "));
      s >> r.iterations >> r.evaluations;
    }
    if (line.find("Force two-norm initial, final = ") != std::string::npos) {
      std::istringstream s(after(line, "Force two-norm initial, final = "));
      s >> r.force_norm_initial >> r.force_norm_final;
    }
  }
  while (!r.stopping_criterion.empty() &&
         std::isspace(static_cast<unsigned char>(r.stopping_criterion.back())))
    r.stopping_criterion.pop_back();
  return r;
}

} // namespace psm::lammps
