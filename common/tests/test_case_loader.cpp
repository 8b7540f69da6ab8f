// The case loader: every error path names the file, the key, the value and the valid range or
// names; overrides, effective_yaml, sweeps; the real case files under cases/.
#include "common/cases/case_spec.h"

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

namespace psm::cases {
namespace {

namespace fs = std::filesystem;

const Registries& registries() {
  static const Registries r{{"exact", "paper", "paper-fit8"},
                            {"auto", "element", "springs", "cst"}};
  return r;
}

const std::string file = "cases/t.yaml";

// A valid case; each error test makes one change to it.
const std::string base = R"(case: t
description: a small test case
geometry:
  type: rectangle
  width: 0.1
  height: 0.2
particles:
  distribution: hex
  spacing: 0.005
  seed: 1
material:
  density: 2500
  youngs_modulus: 38e9
  poissons_ratio: 0.23
  plane_state: plane-strain
model:
  calibration: exact
boundary_conditions:
  - on: bottom
    uy: 0
  - on: bottom-left
    ux: 0
loads:
  - on: top
    traction: [0, -1.0e6]
solver:
  method: auto
  threads: 0
  explicit:
    damping: local
    damping_coefficient: 0.7
    time_step_safety: 0.9
    time_step: 0
    max_steps: 1000
    tolerance: 1e-9
    check_interval: 100
outputs:
  fields: true
)";

/// The base text with the first `from` replaced by `to`.
std::string changed(const std::string& from, const std::string& to) {
  std::string text = base;
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "'" << from << "' is not in the base text";
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

CaseSpec load(const std::string& text, const std::vector<Override>& overrides = {}) {
  return load_case_from_string(text, file, overrides, registries());
}

/// The error loading `text` gives; a test failure when it gives none.
CaseError error_of(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    load(text, overrides);
  } catch (const CaseError& e) {
    return e;
  }
  ADD_FAILURE() << "no CaseError for:\n" << text;
  return CaseError("", "", "", "");
}

void expect_parts(const CaseError& e, std::initializer_list<std::string> parts) {
  const std::string what = e.what();
  for (const auto& p : parts)
    EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
}

/// The message of a file error: file, "key = value", and the expected parts.
void expect_error(const std::string& text, const std::string& key, const std::string& value,
                  std::initializer_list<std::string> parts) {
  const CaseError e = error_of(text);
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.key(), key);
  EXPECT_EQ(e.value(), value);
  const std::string head = file + ": " + key + (value.empty() ? "" : " = " + value) + ": ";
  EXPECT_EQ(std::string(e.what()).rfind(head, 0), 0u) << e.what();
  expect_parts(e, parts);
}

TEST(CaseLoader, BaseTextLoads) {
  const CaseSpec s = load(base);
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.file, file);
  EXPECT_EQ(s.geometry.width, 0.1);
  EXPECT_EQ(s.material.youngs_modulus, 38e9);
  ASSERT_EQ(s.boundary_conditions.size(), 2u);
  EXPECT_TRUE(s.boundary_conditions[0].has_uy);
  EXPECT_FALSE(s.boundary_conditions[0].has_ux);
  EXPECT_EQ(s.boundary_conditions[1].on.where, "bottom-left");
  ASSERT_EQ(s.loads.size(), 1u);
  EXPECT_EQ(s.loads[0].traction_y, -1.0e6);
  EXPECT_EQ(s.solver.explicit_settings.max_steps, 1000);
}

// ---- the file ---------------------------------------------------------------------------------

TEST(CaseLoaderFile, Missing) {
  try {
    load_case("/nonexistent/dir/x.yaml", {}, registries());
    FAIL();
  } catch (const CaseError& e) {
    expect_parts(e, {"/nonexistent/dir/x.yaml: ", "no such file"});
  }
}

TEST(CaseLoaderFile, DirectoryIsNotACaseFile) {
  try {
    load_case(fs::temp_directory_path().string(), {}, registries());
    FAIL();
  } catch (const CaseError& e) {
    expect_parts(e, {fs::temp_directory_path().string(), "is a directory"});
  }
}

TEST(CaseLoaderFile, Unreadable) {
  const fs::path path = fs::temp_directory_path() / "psm_case_unreadable.yaml";
  std::ofstream(path) << base;
  fs::permissions(path, fs::perms::none);
  if (std::ifstream(path).good()) { // root reads anything
    fs::remove(path);
    GTEST_SKIP() << "running with permission to read a mode-000 file";
  }
  try {
    load_case(path.string(), {}, registries());
    ADD_FAILURE();
  } catch (const CaseError& e) {
    expect_parts(e, {path.string(), "cannot read"});
  }
  fs::remove(path);
}

TEST(CaseLoaderFile, YamlSyntaxErrorHasLineAndColumn) {
  const CaseError e = error_of("case: t\ngeometry: a: b\n");
  expect_parts(e, {file + ": ", "YAML syntax error", "line 2", "column"});
}

TEST(CaseLoaderFile, TopLevelMustBeAMap) {
  expect_parts(error_of("- a\n- b\n"), {file, "top level must be a map", "got a list"});
  expect_parts(error_of("just text\n"), {file, "top level must be a map", "got a scalar"});
  expect_parts(error_of(""), {file, "top level must be a map", "empty"});
}

// ---- keys -------------------------------------------------------------------------------------

TEST(CaseLoaderKeys, UnknownTopLevelKeySuggests) {
  expect_error(changed("material:", "materail:"), "materail",
               "{density: 2500, youngs_modulus: 38e9, poissons_ratio: 0.23, plane_state: "
               "plane-strain}",
               {"unknown key", "did you mean 'material'?",
                "valid keys in the top level: case, description, expected, geometry"});
}

TEST(CaseLoaderKeys, UnknownNestedKeySuggests) {
  expect_error(changed("poissons_ratio: 0.23", "poisons_ratio: 0.23"), "material.poisons_ratio",
               "0.23",
               {"did you mean 'poissons_ratio'?",
                "valid keys in material: density, youngs_modulus, poissons_ratio, plane_state"});
}

TEST(CaseLoaderKeys, UnknownKeyInAListItem) {
  expect_error(changed("    ux: 0", "    ux: 0\n    uz: 0"), "boundary_conditions.1.uz", "0",
               {"did you mean", "valid keys in boundary_conditions.1: on, ux, uy, vx, vy, point"});
}

TEST(CaseLoaderKeys, UnknownKeyFarFromAnyHasNoSuggestion) {
  const CaseError e = error_of(changed("  fields: true", "  fields: true\n  zzzzzzz: 1"));
  EXPECT_EQ(e.key(), "outputs.zzzzzzz");
  EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  expect_parts(e, {"apparent_moduli, cst_comparison, fields"});
}

TEST(CaseLoaderKeys, DuplicateKey) {
  expect_error(changed("  seed: 1", "  seed: 1\n  seed: 2"), "particles.seed", "2",
               {"duplicate key"});
}

TEST(CaseLoaderKeys, MissingRequiredKeys) {
  expect_error(changed("case: t\n", ""), "case", "", {"missing required key"});
  expect_error(changed("    traction: [0, -1.0e6]\n", ""), "loads.0", "{on: top}",
               {"needs one of traction, pressure, force, body_force"});
  expect_error(changed("  width: 0.1\n", ""), "geometry.width", "",
               {"missing required key", "required when geometry.type = rectangle"});
  const std::string no_bcs = changed(
      "boundary_conditions:\n  - on: bottom\n    uy: 0\n  - on: bottom-left\n    ux: 0\n", "");
  expect_error(no_bcs, "boundary_conditions", "", {"missing required key"});
}

TEST(CaseLoaderKeys, EmptyCaseName) {
  expect_error(changed("case: t", "case: \"\""), "case", "", {"must not be empty"});
}

TEST(CaseLoaderKeys, EmptyBoundaryConditionList) {
  const std::string text =
      changed("boundary_conditions:\n  - on: bottom\n    uy: 0\n  - on: bottom-left\n    ux: 0\n",
              "boundary_conditions: []\n");
  expect_error(text, "boundary_conditions", "[]", {"at least 1 item"});
}

// ---- types ------------------------------------------------------------------------------------

TEST(CaseLoaderTypes, StringForANumber) {
  expect_error(changed("density: 2500", "density: heavy"), "material.density", "heavy",
               {"not a number", "expected a number"});
}

TEST(CaseLoaderTypes, MapForAScalar) {
  expect_error(changed("spacing: 0.005", "spacing: {h: 0.005}"), "particles.spacing", "{h: 0.005}",
               {"wrong type", "expected a number", "got a map"});
}

TEST(CaseLoaderTypes, ListForAScalar) {
  expect_error(changed("method: auto", "method: [auto]"), "solver.method", "[auto]",
               {"wrong type", "got a list"});
}

TEST(CaseLoaderTypes, ScalarForAList) {
  const std::string text =
      changed("boundary_conditions:\n  - on: bottom\n    uy: 0\n  - on: bottom-left\n    ux: 0\n",
              "boundary_conditions: bottom\n");
  expect_error(text, "boundary_conditions", "bottom",
               {"wrong type", "expected a list of maps", "got a scalar"});
}

TEST(CaseLoaderTypes, ScalarForAMap) {
  expect_error(changed("outputs:\n  fields: true", "outputs: all"), "outputs", "all",
               {"expected a map", "got a scalar"});
}

TEST(CaseLoaderTypes, NonIntegerForAnInteger) {
  expect_error(changed("seed: 1", "seed: 1.5"), "particles.seed", "1.5", {"not an integer"});
  expect_error(changed("max_steps: 1000", "max_steps: many"), "solver.explicit.max_steps", "many",
               {"not a number", "expected an integer"});
}

TEST(CaseLoaderTypes, IntegerInExponentFormIsAccepted) {
  EXPECT_EQ(load(changed("max_steps: 1000", "max_steps: 1e6")).solver.explicit_settings.max_steps,
            1000000);
}

TEST(CaseLoaderTypes, NanAndInfAreNotFinite) {
  for (const std::string v : {"nan", ".nan", "inf", "-.inf", ".Inf", "1e999"})
    expect_error(changed("poissons_ratio: 0.23", "poissons_ratio: " + v), "material.poissons_ratio",
                 v, {"not a finite number"});
}

TEST(CaseLoaderTypes, NullValue) {
  expect_error(changed("density: 2500", "density:"), "material.density", "",
               {"has no value", "expected a number"});
}

TEST(CaseLoaderTypes, BoolMustBeTrueOrFalse) {
  expect_error(changed("fields: true", "fields: maybe"), "outputs.fields", "maybe",
               {"expected true or false"});
}

TEST(CaseLoaderTypes, TractionIsExactlyTwoFiniteNumbersOrExpressions) {
  expect_error(changed("[0, -1.0e6]", "[0, -1.0e6, 0]"), "loads.0.traction", "[0, -1.0e6, 0]",
               {"exactly 2 numbers", "got 3"});
  expect_error(changed("[0, -1.0e6]", "5"), "loads.0.traction", "5",
               {"wrong type", "exactly 2 numbers"});
  expect_error(changed("[0, -1.0e6]", "[0, .nan]"), "loads.0.traction.1", ".nan",
               {"not a finite number"});
  // a word is an expression of x, y and the constants: an unknown name is named
  expect_error(changed("[0, -1.0e6]", "[0, big]"), "loads.0.traction.1", "big",
               {"bad expression", "unknown name 'big'", "variables: x, y"});
}

// ---- ranges -----------------------------------------------------------------------------------

struct RangeCase {
  std::string from, to, key, value, range;
};

TEST(CaseLoaderRanges, OutOfRangeNamesTheRange) {
  const std::vector<RangeCase> cases = {
      {"density: 2500", "density: 0", "material.density", "0", "in (0, 1.0e+06]"},
      {"youngs_modulus: 38e9", "youngs_modulus: -1", "material.youngs_modulus", "-1",
       "in (0, 1.0e+15]"},
      {"youngs_modulus: 38e9", "youngs_modulus: 1e308", "material.youngs_modulus", "1e308",
       "in (0, 1.0e+15]"},
      {"spacing: 0.005", "spacing: 0", "particles.spacing", "0", "> 0"},
      {"width: 0.1", "width: -0.1", "geometry.width", "-0.1", "in [1.0e-06, 1.0e+06]"},
      {"height: 0.2", "height: 0", "geometry.height", "0", "in [1.0e-06, 1.0e+06]"},
      {"type: rectangle", "type: rectangle\n  thickness: 0", "geometry.thickness", "0",
       "in (0, 1.0e+06]"},
      {"[0, -1.0e6]", "[0, -1e308]", "loads.0.traction.1", "-1e308", "in [-1.0e+15, 1.0e+15]"},
      {"seed: 1", "seed: -1", "particles.seed", "-1", ">= 0"},
      {"threads: 0", "threads: -2", "solver.threads", "-2", ">= 0"},
      {"damping_coefficient: 0.7", "damping_coefficient: 1", "solver.explicit.damping_coefficient",
       "1", "in [0, 1)"},
      {"damping_coefficient: 0.7", "damping_coefficient: -0.1",
       "solver.explicit.damping_coefficient", "-0.1", "in [0, 1)"},
      {"time_step_safety: 0.9", "time_step_safety: 0", "solver.explicit.time_step_safety", "0",
       "in (0, 2]"},
      {"time_step_safety: 0.9", "time_step_safety: 2.5", "solver.explicit.time_step_safety", "2.5",
       "in (0, 2]"},
      {"time_step: 0", "time_step: -1e-6", "solver.explicit.time_step", "-1e-6", ">= 0"},
      {"max_steps: 1000", "max_steps: 0", "solver.explicit.max_steps", "0", ">= 1"},
      {"tolerance: 1e-9", "tolerance: 1", "solver.explicit.tolerance", "1", "in (0, 1)"},
      {"tolerance: 1e-9", "tolerance: 0", "solver.explicit.tolerance", "0", "in (0, 1)"},
      {"check_interval: 100", "check_interval: 0", "solver.explicit.check_interval", "0", ">= 1"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.to);
    expect_error(changed(c.from, c.to), c.key, c.value, {"out of range", "must be " + c.range});
  }
}

TEST(CaseLoaderRanges, ClosedEndsAreAccepted) {
  const CaseSpec s = load(changed("damping_coefficient: 0.7", "damping_coefficient: 0"));
  EXPECT_EQ(s.solver.explicit_settings.damping_coefficient, 0.0);
  EXPECT_EQ(load(changed("time_step_safety: 0.9", "time_step_safety: 2"))
                .solver.explicit_settings.time_step_safety,
            2.0);
  EXPECT_EQ(load(changed("seed: 1", "seed: 0")).particles.seed, 0u);
}

TEST(CaseLoaderRanges, PoissonsRatioAgainstThePlaneState) {
  expect_error(changed("poissons_ratio: 0.23", "poissons_ratio: 0.50"), "material.poissons_ratio",
               "0.50",
               {"out of range", "plane-strain needs -1 < nu <= 0.4999", "positive definite"});
  expect_error(changed("poissons_ratio: 0.23", "poissons_ratio: -1"), "material.poissons_ratio",
               "-1", {"plane-strain needs -1 < nu <= 0.4999"});
  const std::string stress = changed("plane_state: plane-strain", "plane_state: plane-stress");
  EXPECT_EQ(load(stress, {{"material.poissons_ratio", "0.6"}}).material.poissons_ratio, 0.6);
  const CaseError e = error_of(stress, {{"material.poissons_ratio", "1"}});
  expect_parts(
      e, {"material.poissons_ratio = 1", "plane-stress needs -1 < nu < 1", "positive definite"});
}

// ---- names ------------------------------------------------------------------------------------

TEST(CaseLoaderNames, UnknownNamesListTheRegistry) {
  expect_error(
      changed("distribution: hex", "distribution: hexx"), "particles.distribution", "hexx",
      {"unknown name", "valid names: hex, grid, mesh, packed, jitter", "did you mean 'hex'"});
  expect_error(changed("calibration: exact", "calibration: exakt"), "model.calibration", "exakt",
               {"valid names: exact, paper, paper-fit8", "did you mean 'exact'"});
  expect_error(changed("calibration: exact", "calibration: exact\n  features: fracture"),
               "model.features", "fracture", {"valid names: elastic, failure"});
  expect_error(changed("plane_state: plane-strain", "plane_state: strain"), "material.plane_state",
               "strain", {"valid names: plane-strain, plane-stress"});
  expect_error(changed("type: rectangle", "type: circle"), "geometry.type", "circle",
               {"valid names: rectangle, dogbone, gmsh, domain, disc"});
  expect_error(changed("  - on: bottom\n", "  - on: bottm\n"), "boundary_conditions.0.on", "bottm",
               {"bottom, top, left, right, bottom-left, bottom-right, top-left, top-right, point",
                "did you mean 'bottom'"});
  expect_error(changed("method: auto", "method: implicit"), "solver.method", "implicit",
               {"valid names: auto, static, explicit"});
  expect_error(changed("damping: local", "damping: cundall"), "solver.explicit.damping", "cundall",
               {"valid names: local, viscous, none"});
  // Force-kernel names come from the solver's registry (passed in).
  expect_error(changed("method: auto", "method: auto\n  force_kernel: fast"), "solver.force_kernel",
               "fast", {"valid names: auto, element, springs, cst"});
}

TEST(CaseLoaderNames, WithoutACalibrationRegistryAnyCalibrationIsAccepted) {
  const CaseSpec s = load_case_from_string(changed("calibration: exact", "calibration: mine"), file,
                                           {}, Registries{});
  EXPECT_EQ(s.model.calibration, "mine");
}

// ---- cross-field checks -----------------------------------------------------------------------

const std::string dogbone_geometry = "geometry:\n  type: dogbone\n";

TEST(CaseLoaderCross, DogboneDimensions) {
  const std::string geometry = "geometry:\n  type: rectangle\n  width: 0.1\n  height: 0.2\n";
  const CaseSpec s = load(changed(geometry, dogbone_geometry));
  EXPECT_EQ(s.geometry.kind, Geometry::Kind::dogbone);
  EXPECT_EQ(s.geometry.gauge_width, 0.025);
  expect_error(changed(geometry, dogbone_geometry + "  gauge_width: 0.05\n"),
               "geometry.gauge_width", "0.05", {"must be < geometry.grip_width = 0.05"});
  expect_error(changed(geometry, dogbone_geometry + "  gauge_length: 0.2\n"),
               "geometry.gauge_length", "0.2", {"must be < geometry.total_length = 0.15"});
}

TEST(CaseLoaderCross, GmshNeedsAnExistingMeshFile) {
  const std::string geometry = "geometry:\n  type: rectangle\n  width: 0.1\n  height: 0.2\n";
  expect_error(changed(geometry, "geometry:\n  type: gmsh\n"), "geometry.mesh_file", "",
               {"missing required key", "required when geometry.type = gmsh"});
  const CaseError e = error_of(changed(geometry, "geometry:\n  type: gmsh\n  mesh_file: m.msh\n"));
  EXPECT_EQ(e.key(), "geometry.mesh_file");
  EXPECT_EQ(e.value(), "m.msh");
  const std::string resolved = (fs::current_path() / "cases" / "m.msh").string();
  expect_parts(e, {file, "mesh file not found: " + resolved});
}

TEST(CaseLoaderCross, GmshMeshFileIsResolvedAgainstTheCaseDirectory) {
  const fs::path dir = fs::temp_directory_path() / "psm_case_gmsh";
  fs::create_directories(dir / "meshes");
  std::ofstream(dir / "meshes" / "m.msh") << "$MeshFormat\n";
  const fs::path case_file = dir / "g.yaml";
  std::ofstream(case_file) << changed("  type: rectangle\n",
                                      "  type: gmsh\n  mesh_file: meshes/m.msh\n");
  const CaseSpec s = load_case(case_file.string(), {}, registries());
  EXPECT_EQ(s.geometry.kind, Geometry::Kind::gmsh);
  EXPECT_EQ(s.geometry.mesh_file, (dir / "meshes" / "m.msh").string());
  fs::remove_all(dir);
}

TEST(CaseLoaderCross, PointIffOnPoint) {
  expect_error(changed("  - on: bottom-left\n    ux: 0", "  - on: point\n    ux: 0"),
               "boundary_conditions.1.point", "",
               {"missing required key", "required when boundary_conditions.1.on = point"});
  expect_error(changed("    ux: 0", "    ux: 0\n    point: [0, 0]"), "boundary_conditions.1.point",
               "[0, 0]", {"only allowed when boundary_conditions.1.on = point"});
  const CaseSpec s = load(
      changed("  - on: bottom-left\n    ux: 0", "  - on: point\n    point: [0.05, 0]\n    ux: 0"));
  EXPECT_EQ(s.boundary_conditions[1].on.where, "point");
  EXPECT_EQ(s.boundary_conditions[1].on.x, 0.05);
  EXPECT_EQ(s.boundary_conditions[1].on.y, 0.0);
}

TEST(CaseLoaderCross, BoundaryConditionNeedsAComponent) {
  expect_error(changed("  - on: bottom\n    uy: 0\n", "  - on: bottom\n"), "boundary_conditions.0",
               "{on: bottom}", {"needs at least one of ux, uy"});
}

// ---- overrides --------------------------------------------------------------------------------

TEST(CaseLoaderOverrides, Parse) {
  EXPECT_EQ(parse_override("material.poissons_ratio=0.3"),
            (Override{"material.poissons_ratio", "0.3"}));
  EXPECT_EQ(parse_override(" loads.0.traction = [0,-2e6] "),
            (Override{"loads.0.traction", "[0,-2e6]"}));
  EXPECT_EQ(parse_override("a=b=c").value, "b=c");
  for (const std::string bad : {"material.poissons_ratio", "=0.3", " =0.3", "a..b=1", ".a=1"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parse_override(bad), CaseError);
  }
  try {
    parse_override("material.poissons_ratio");
  } catch (const CaseError& e) {
    expect_parts(e, {"--set", "material.poissons_ratio", "key=value"});
  }
}

TEST(CaseLoaderOverrides, ChangeTheValue) {
  const CaseSpec s = load(base, {{"material.poissons_ratio", "0.3"},
                                 {"loads.0.traction", "[0,-2e6]"},
                                 {"boundary_conditions.1.ux", "1e-3"}});
  EXPECT_EQ(s.material.poissons_ratio, 0.3);
  EXPECT_EQ(s.loads[0].traction_y, -2e6);
  EXPECT_EQ(s.boundary_conditions[1].ux, 1e-3);
  EXPECT_NE(s.effective_yaml.find("poissons_ratio: 0.3\n"), std::string::npos);
  EXPECT_EQ(load(base, {{"loads.0.traction.0", "5"}}).loads[0].traction_x, 5.0);
  EXPECT_EQ(
      load(base, {{"particles.spacing", "1e-3"}, {"particles.spacing", "2e-3"}}).particles.spacing,
      2e-3); // the last one wins
}

TEST(CaseLoaderOverrides, CreateADeclaredAbsentKey) {
  const std::string minimal = "case: m\ngeometry: {width: 1, height: 1}\nboundary_conditions: "
                              "[{on: bottom, ux: 0, uy: 0}]\n";
  const CaseSpec s = load(minimal, {{"solver.explicit.damping", "none"},
                                    {"outputs.cst_comparison", "true"},
                                    {"boundary_conditions.0.on", "point"},
                                    {"boundary_conditions.0.point", "[1, 2]"}});
  EXPECT_EQ(model::name_of(s.solver.explicit_settings.damping), "none");
  EXPECT_TRUE(s.outputs.cst_comparison);
  EXPECT_EQ(s.boundary_conditions[0].on.x, 1.0);
  EXPECT_EQ(s.boundary_conditions[0].on.y, 2.0);
  const CaseError e = error_of(minimal, {{"boundary_conditions.0.point", "[1, 2]"}});
  EXPECT_EQ(e.file(), file + " (--set boundary_conditions.0.point=[1, 2])");
  expect_parts(e, {"only allowed when boundary_conditions.0.on = point"});
}

TEST(CaseLoaderOverrides, AreValidatedLikeTheFile) {
  const CaseError nu = error_of(base, {{"material.poissons_ratio", "0.5"}});
  EXPECT_EQ(nu.file(), file + " (--set material.poissons_ratio=0.5)");
  expect_parts(nu, {"cases/t.yaml (--set material.poissons_ratio=0.5): material.poissons_ratio = "
                    "0.5: out of range: plane-strain needs -1 < nu <= 0.4999"});
  const CaseError h = error_of(base, {{"particles.spacing", "-1"}});
  expect_parts(h, {"(--set particles.spacing=-1)", "particles.spacing = -1", "must be > 0"});
  const CaseError seed = error_of(base, {{"particles.seed", "abc"}});
  expect_parts(seed, {"(--set particles.seed=abc)", "not a number"});
  const CaseError name = error_of(base, {{"particles.distribution", "hexagon"}});
  expect_parts(name, {"(--set particles.distribution=hexagon)", "hex, grid, mesh, packed, jitter"});
  const CaseError traction = error_of(base, {{"loads.0.traction", "[0, 1, 2]"}});
  expect_parts(traction, {"(--set loads.0.traction=[0, 1, 2])", "exactly 2 numbers"});
}

TEST(CaseLoaderOverrides, UnknownKeyNamesTheOverride) {
  const CaseError e = error_of(base, {{"material.poisons_ratio", "0.3"}});
  EXPECT_EQ(e.file(), file + " (--set material.poisons_ratio=0.3)");
  EXPECT_EQ(e.key(), "material.poisons_ratio");
  EXPECT_EQ(e.value(), "0.3");
  expect_parts(e, {"did you mean 'poissons_ratio'?", "density, youngs_modulus, poissons_ratio"});
  expect_parts(error_of(base, {{"solver.explicit.dampin", "none"}}),
               {"(--set solver.explicit.dampin=none)", "did you mean 'damping'"});
  expect_parts(error_of(base, {{"loads.first.traction", "[0, 1]"}}),
               {"(--set loads.first.traction=[0, 1])", "expected an item index"});
}

TEST(CaseLoaderOverrides, IndexPastTheEnd) {
  const CaseError e = error_of(base, {{"loads.1.traction", "[0, 1]"}});
  EXPECT_EQ(e.file(), file + " (--set loads.1.traction=[0, 1])");
  expect_parts(e, {"loads.1.traction = [0, 1]", "past the end of loads (1 item)"});
  expect_parts(error_of(base, {{"loads.0.traction.2", "1"}}), {"expected an index 0 to 1"});
}

TEST(CaseLoaderOverrides, ValueIsYaml) {
  expect_parts(error_of(base, {{"material.density", "[1, "}}),
               {"(--set material.density=[1, )", "YAML syntax error"});
  expect_parts(error_of(base, {{"material.density", "[1, 2]"}}),
               {"(--set material.density=[1, 2])", "got a list"});
}

// ---- effective_yaml and defaults --------------------------------------------------------------

TEST(CaseLoaderEffective, DefaultsAreFilled) {
  const CaseSpec s = load(
      "case: m\ngeometry: {width: 1, height: 2}\nboundary_conditions: [{on: bottom, uy: 0}]\n");
  EXPECT_EQ(s.particles, Particles{});
  EXPECT_EQ(s.material, model::Material{});
  EXPECT_EQ(s.model, Model{});
  EXPECT_EQ(s.solver, Solver{});
  EXPECT_EQ(s.outputs, Outputs{});
  EXPECT_TRUE(s.loads.empty());
  EXPECT_TRUE(s.sweeps.empty());
  EXPECT_EQ(s.geometry.thickness, Geometry{}.thickness);
  EXPECT_EQ(s.geometry.grip_width, Geometry{}.grip_width);
  for (const std::string key :
       {"max_steps: 2000000", "damping: local", "renumbering: hilbert", "youngs_modulus: 3.8e+10",
        "plane_state: plane-strain", "fields: true", "tolerance: 1.0e-09", "sweeps: []"})
    EXPECT_NE(s.effective_yaml.find(key), std::string::npos) << key << "\n" << s.effective_yaml;
}

TEST(CaseLoaderEffective, RoundTrips) {
  const std::vector<Override> overrides = {
      {"material.poissons_ratio", "0.1234567890123456789"},
      {"geometry.height", "0.17320508075688773"},
      {"description", R"("two\nlines: \"quoted\" # not a comment, ν₂ — é")"},
      {"particles.seed", "12345678901"}};
  const CaseSpec a = load(base, overrides);
  const CaseSpec b = load(a.effective_yaml);
  EXPECT_EQ(a, b) << a.effective_yaml;
  EXPECT_EQ(b.geometry.height, 0.17320508075688773);
  EXPECT_EQ(b.material.poissons_ratio, 0.1234567890123456789);
  EXPECT_EQ(b.description, "two\nlines: \"quoted\" # not a comment, ν₂ — é");
  EXPECT_EQ(b.particles.seed, 12345678901u);
}

// ---- the real case files and their sweeps -----------------------------------------------------

CaseSpec load_real(const std::string& name, const std::vector<Override>& overrides = {}) {
  return load_case(std::string(PSM_CASES_DIR) + "/" + name + ".yaml", overrides, registries());
}

TEST(CaseFiles, FiveDistributions) {
  const CaseSpec s = load_real("five-distributions");
  EXPECT_EQ(s.name, "five-distributions");
  EXPECT_EQ(s.geometry.kind, Geometry::Kind::rectangle);
  EXPECT_EQ(s.geometry.width, 0.1);
  EXPECT_EQ(s.geometry.height, 0.2);
  EXPECT_EQ(s.particles.distribution, "hex");
  EXPECT_EQ(s.particles.spacing, 0.005);
  EXPECT_EQ(s.particles.seed, 1u);
  EXPECT_EQ(s.material, model::Material{}); // rock-38
  ASSERT_EQ(s.boundary_conditions.size(), 2u);
  EXPECT_EQ(s.boundary_conditions[0].on.where, "bottom");
  EXPECT_TRUE(s.boundary_conditions[0].has_uy && !s.boundary_conditions[0].has_ux);
  EXPECT_EQ(s.boundary_conditions[1].on.where, "bottom-left");
  EXPECT_TRUE(s.boundary_conditions[1].has_ux && !s.boundary_conditions[1].has_uy);
  ASSERT_EQ(s.loads.size(), 1u);
  EXPECT_EQ(s.loads[0].on.where, "top");
  EXPECT_EQ(s.loads[0].traction_x, 0.0);
  EXPECT_EQ(s.loads[0].traction_y, -1.0e6);
  EXPECT_TRUE(s.outputs.apparent_moduli);
  EXPECT_FALSE(s.outputs.fields);
  EXPECT_NE(s.expected.find("40.1225 GPa"), std::string::npos);
  EXPECT_NE(s.expected.find("0.29870"), std::string::npos);

  const auto variants = expand_sweeps(s);
  ASSERT_EQ(variants.size(), 45u + 5u);
  EXPECT_EQ(variants[0].id, "distribution=hex,calibration=exact,spacing=0.005");
  EXPECT_EQ(variants[1].id, "distribution=hex,calibration=exact,spacing=0.0025"); // last fastest
  EXPECT_EQ(variants[3].id, "distribution=hex,calibration=paper,spacing=0.005");
  EXPECT_EQ(variants[44].id, "distribution=jitter,calibration=paper-fit8,spacing=0.00125");
  EXPECT_EQ(variants[45].id, "distribution=hex,method=explicit");
  EXPECT_EQ(variants[49].id, "distribution=jitter,method=explicit");
  EXPECT_EQ(variants[45].overrides, (std::vector<Override>{{"particles.distribution", "hex"},
                                                           {"solver.method", "explicit"}}));
}

TEST(CaseFiles, ElasticBlock) {
  const CaseSpec s = load_real("elastic-block");
  EXPECT_EQ(s.name, "elastic-block");
  EXPECT_EQ(s.geometry.width, 0.18);
  EXPECT_EQ(s.geometry.height, 0.17320508075688773);
  EXPECT_EQ(s.particles.distribution, "hex");
  EXPECT_EQ(s.particles.spacing, 0.02);
  EXPECT_EQ(model::name_of(s.particles.renumbering), "hilbert");
  ASSERT_EQ(s.boundary_conditions.size(), 1u);
  EXPECT_TRUE(s.boundary_conditions[0].has_ux && s.boundary_conditions[0].has_uy);
  EXPECT_EQ(s.boundary_conditions[0].ux, 0.0);
  EXPECT_EQ(s.loads[0].traction_y, -1.0e6);
  EXPECT_TRUE(s.outputs.cst_comparison);
  EXPECT_TRUE(s.outputs.fields);
  const auto variants = expand_sweeps(s);
  ASSERT_EQ(variants.size(), 3u);
  EXPECT_EQ(variants[0].id, "calibration=exact");
  EXPECT_EQ(variants[2].id, "calibration=paper-fit8");
}

TEST(CaseFiles, EveryVariantLoadsWithItsOverrides) {
  for (const std::string name : {"five-distributions", "elastic-block"}) {
    const CaseSpec s = load_real(name);
    EXPECT_EQ(load_case_from_string(s.effective_yaml, s.file, {}, registries()), s) << name;
    for (const auto& v : expand_sweeps(s)) {
      SCOPED_TRACE(name + " " + v.id);
      const CaseSpec variant = load_real(name, v.overrides);
      for (const auto& o : v.overrides) {
        if (o.key == "particles.distribution") {
          EXPECT_EQ(variant.particles.distribution, o.value);
        } else if (o.key == "model.calibration") {
          EXPECT_EQ(variant.model.calibration, o.value);
        } else if (o.key == "particles.spacing") {
          EXPECT_EQ(variant.particles.spacing, std::stod(o.value));
        } else if (o.key == "solver.method") {
          EXPECT_EQ(model::name_of(variant.solver.method), o.value);
        } else {
          ADD_FAILURE() << "unexpected sweep key " << o.key;
        }
      }
    }
  }
}

TEST(CaseFiles, HeadersStateTheAssumptions) {
  for (const std::string name : {"five-distributions", "elastic-block"}) {
    std::ifstream in(std::string(PSM_CASES_DIR) + "/" + name + ".yaml");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.rfind("# " + name + ":", 0), 0u) << name;
    EXPECT_NE(text.find("# assumed:"), std::string::npos) << name;
  }
}

TEST(CaseFiles, ReadmeWorkedExampleLoads) {
  std::ifstream in(std::string(PSM_CASES_DIR) + "/README.md");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto begin = text.find("```yaml\n");
  ASSERT_NE(begin, std::string::npos);
  const auto end = text.find("```", begin + 8);
  const CaseSpec s = load(text.substr(begin + 8, end - begin - 8));
  EXPECT_EQ(s.name, "plate-tension");
  EXPECT_EQ(s.material.plane_state, model::PlaneState::plane_stress);
  const auto variants = expand_sweeps(s);
  ASSERT_EQ(variants.size(), 2u);
  EXPECT_EQ(variants[1].id, "spacing=0.0025");
}

// ---- sweeps -----------------------------------------------------------------------------------

TEST(CaseLoaderSweeps, NoSweepsIsOneBaseVariant) {
  const auto variants = expand_sweeps(load(base));
  ASSERT_EQ(variants.size(), 1u);
  EXPECT_EQ(variants[0].id, "base");
  EXPECT_TRUE(variants[0].overrides.empty());
}

TEST(CaseLoaderSweeps, ListValuedAxis) {
  const CaseSpec s = load(
      base +
      "sweeps:\n  - loads.0.traction: [[0, -1e6], [0, -2e6]]\n    outputs.fields: [true, false]\n");
  const auto variants = expand_sweeps(s);
  ASSERT_EQ(variants.size(), 4u);
  EXPECT_EQ(variants[1].id, "traction=[0, -1e6],fields=false");
  EXPECT_EQ(load(base, variants[3].overrides).loads[0].traction_y, -2e6);
  EXPECT_EQ(load(s.effective_yaml), s);
}

TEST(CaseLoaderSweeps, KeysAreValidatedAgainstTheSchema) {
  expect_error(base + "sweeps:\n  - particles.distrbution: [hex]\n",
               "sweeps.0.particles.distrbution", "[hex]", {"did you mean 'distribution'?"});
  expect_error(base + "sweeps:\n  - sweeps.0: [hex]\n", "sweeps.0.sweeps.0", "[hex]",
               {"cannot sweep the sweeps"});
  expect_error(base + "sweeps:\n  - particles.spacing: []\n", "sweeps.0.particles.spacing", "[]",
               {"non-empty list of values"});
  expect_error(base + "sweeps:\n  - particles.spacing: 0.1\n", "sweeps.0.particles.spacing", "0.1",
               {"non-empty list of values"});
  expect_error(base + "sweeps: [{}]\n", "sweeps.0", "{}", {"at least one axis"});
}

TEST(CaseLoaderSweeps, EveryValueIsValidated) {
  expect_error(base + "sweeps:\n  - particles.distribution: [hex, hexx]\n",
               "sweeps.0.particles.distribution", "hexx",
               {"unknown name", "hex, grid, mesh, packed, jitter"});
  expect_error(base + "sweeps:\n  - particles.spacing: [0.005]\n  - particles.spacing: [-1]\n",
               "sweeps.1.particles.spacing", "-1", {"must be > 0"});
  expect_error(base + "sweeps:\n  - material.poissons_ratio: [0.2, 0.6]\n",
               "sweeps.0.material.poissons_ratio", "0.6", {"plane-strain needs -1 < nu <= 0.4999"});
  expect_error(base + "sweeps:\n  - loads.3.traction: [[0, 1]]\n", "sweeps.0.loads.3.traction",
               "[0, 1]", {"past the end of loads (1 item)"});
}

// ---- the rest of the API ----------------------------------------------------------------------

TEST(CaseLoaderSchema, DescribeListsEveryKey) {
  const std::string d = describe_schema();
  EXPECT_EQ(d.rfind("| key | type | default | range / names | help |", 0), 0u);
  for (const std::string row :
       {"| `case` | string | *required*", "| `geometry.type` | name | `rectangle` |",
        "| `material.poissons_ratio` | number | `0.23` | plane-strain: (-1, 0.5); plane-stress: "
        "(-1, 1)",
        "| `solver.explicit.damping_coefficient` | number | `0.7` | in [0, 1) |",
        "| `particles.distribution` | name | `hex` | hex, grid, mesh, packed, jitter |",
        "`boundary_conditions.<i>.point`", "`loads.<i>.traction`", "`sweeps`"})
    EXPECT_NE(d.find(row), std::string::npos) << row;
  EXPECT_NE(describe_schema(registries()).find("exact, paper, paper-fit8"), std::string::npos);
}

TEST(CaseLoaderSchema, ApparentModuli) {
  model::Material m; // rock-38, plane strain
  EXPECT_DOUBLE_EQ(model::apparent_youngs_modulus(m), 38e9 / (1 - 0.23 * 0.23));
  EXPECT_NEAR(model::apparent_youngs_modulus(m), 40.1225e9, 1e5);
  EXPECT_DOUBLE_EQ(model::apparent_poissons_ratio(m), 0.23 / 0.77);
  EXPECT_NEAR(model::apparent_poissons_ratio(m), 0.29870, 1e-5);
  m.plane_state = model::PlaneState::plane_stress;
  EXPECT_EQ(model::apparent_youngs_modulus(m), 38e9);
  EXPECT_EQ(model::apparent_poissons_ratio(m), 0.23);
  EXPECT_EQ(model::to_string(model::PlaneState::plane_strain), "plane-strain");
  EXPECT_EQ(model::to_string(model::PlaneState::plane_stress), "plane-stress");
}

TEST(CaseLoaderSchema, ErrorMessageFormat) {
  EXPECT_STREQ(CaseError("f.yaml", "a.b", "3", "bad").what(), "f.yaml: a.b = 3: bad");
  EXPECT_STREQ(CaseError("f.yaml", "a.b", "", "missing").what(), "f.yaml: a.b: missing");
  EXPECT_STREQ(CaseError("f.yaml", "", "", "unreadable").what(), "f.yaml: unreadable");
}

} // namespace
} // namespace psm::cases

namespace psm::cases {
namespace {

// Requirement: displacement control shall need a loading duration, and a component shall not be
// both fixed and controlled; a failure scene shall not be solved statically.
TEST(CaseLoaderLoading, DisplacementControlIsChecked) {
  const Registries reg{{"exact", "paper", "paper-fit8"}, {"auto", "element", "springs", "cst"}};
  const std::string base = std::string(PSM_CASES_DIR) + "/five-distributions.yaml";
  const auto error_of = [&](std::vector<Override> o) -> std::string {
    try {
      load_case(base, o, reg);
    } catch (const CaseError& e) {
      return e.what();
    }
    return "";
  };
  const std::string no_duration = error_of({{"boundary_conditions.1.vx", "0.01"}});
  EXPECT_NE(no_duration.find("boundary_conditions.1.vx"), std::string::npos) << no_duration;
  EXPECT_NE(no_duration.find("conflicts with ux"), std::string::npos) << no_duration;
  const std::string controlled = error_of({{"loads", "[]"}, {"boundary_conditions.0.vy", "0.01"}});
  EXPECT_NE(controlled.find("conflicts with uy"), std::string::npos) << controlled;
  const std::string duration =
      error_of({{"loads", "[]"},
                {"boundary_conditions", "[{on: bottom, uy: 0}, {on: "
                                        "bottom-left, ux: 0}, {on: top, vy: -0.01}]"}});
  EXPECT_NE(duration.find("loading.duration"), std::string::npos) << duration;
  const CaseSpec ok = load_case(base,
                                {{"loads", "[]"},
                                 {"boundary_conditions", "[{on: bottom, uy: 0}, {on: bottom-left, "
                                                         "ux: 0}, {on: top, vy: -0.01}]"},
                                 {"loading.duration", "0.001"},
                                 {"model.features", "failure"},
                                 {"outputs.curve", "top"}},
                                reg);
  ASSERT_EQ(ok.boundary_conditions.size(), 3u);
  EXPECT_TRUE(ok.boundary_conditions[2].has_vy);
  EXPECT_DOUBLE_EQ(ok.boundary_conditions[2].vy, -0.01);
  EXPECT_DOUBLE_EQ(ok.loading.duration, 0.001);
  EXPECT_EQ(ok.outputs.curve, "top");
  EXPECT_DOUBLE_EQ(ok.material.cohesion, 3e6);
  const std::string failure_static =
      error_of({{"model.features", "failure"}, {"solver.method", "static"}});
  EXPECT_NE(failure_static.find("solver.method"), std::string::npos) << failure_static;
}

// ---- the FEM reference's settings (fem:) and its case files ----------------------------------

TEST(CaseLoaderFem, DefaultsAndValues) {
  const CaseSpec d = load(base);
  EXPECT_EQ(d.fem, FemSettings{}); // shall default every fem key
  const CaseSpec s = load(base + "fem:\n  failure_model: none\n  linear_solver: cg-amg\n"
                                 "  newton_tolerance: 1e-8\n  max_cutbacks: 3\n  sla_teeth: 4\n");
  EXPECT_EQ(model::name_of(s.fem.linear_solver), "cg-amg");
  EXPECT_EQ(s.fem.newton_tolerance, 1e-8);
  EXPECT_EQ(s.fem.max_cutbacks, 3);
  EXPECT_EQ(s.fem.sla_teeth, 4);
  EXPECT_EQ(load(s.effective_yaml), s); // shall round-trip through effective_yaml
}

TEST(CaseLoaderFem, BadValuesNameTheKey) {
  // shall name the key, the value and the valid names or range
  expect_error(base + "fem:\n  linear_solver: gmres\n", "fem.linear_solver", "gmres",
               {"direct", "cg-amg"});
  expect_error(base + "fem:\n  failure_model: tresca\n", "fem.failure_model", "tresca",
               {"mohr-coulomb", "rankine"});
  expect_error(base + "fem:\n  newton_tolerance: 0\n", "fem.newton_tolerance", "0", {"(0, 1)"});
  expect_error(base + "fem:\n  max_newton_iterations: 0\n", "fem.max_newton_iterations", "0",
               {">= 1"});
  expect_error(base + "fem:\n  max_cutbacks: 31\n", "fem.max_cutbacks", "31", {"[0, 30]"});
  expect_error(base + "fem:\n  sla_teeth: 0\n", "fem.sla_teeth", "0", {"[1, 100]"});
  expect_error(base + "fem:\n  cohesion_softening_modulus: -1\n", "fem.cohesion_softening_modulus",
               "-1", {">= 0"});
  expect_error(base + "fem:\n  newton_tol: 1e-8\n", "fem.newton_tol", "1e-8",
               {"unknown key", "newton_tolerance"});
  // shall refuse a FEM failure model on an elastic scene
  expect_error(base + "fem:\n  failure_model: rankine\n", "fem.failure_model", "rankine",
               {"model.features = failure"});
}

TEST(CaseFiles, UcsCompressionAndTensionBar) {
  const CaseSpec u = load_real("ucs-compression");
  EXPECT_EQ(model::name_of(u.model.features), "failure");
  EXPECT_EQ(model::name_of(u.fem.failure_model), "mohr-coulomb");
  EXPECT_EQ(u.particles.distribution, "mesh");
  EXPECT_EQ(u.geometry.width, 0.05);
  EXPECT_EQ(u.material.cohesion, 3e6);
  EXPECT_EQ(u.material.tensile_strength, 1e6);
  EXPECT_NE(u.expected.find("10.392 MPa"), std::string::npos);
  const auto variants = expand_sweeps(u);
  ASSERT_EQ(variants.size(), 5u);
  EXPECT_EQ(variants[0].id, "sliding_friction_angle=10");
  EXPECT_EQ(load_real("ucs-compression", variants[4].overrides).material.sliding_friction_angle,
            30.0);
  const CaseSpec t = load_real("tension-bar");
  EXPECT_EQ(model::name_of(t.fem.failure_model), "rankine");
  EXPECT_NE(t.expected.find("75 kN"), std::string::npos);
  for (const std::string name : {"ucs-compression", "tension-bar"}) {
    std::ifstream in(std::string(PSM_CASES_DIR) + "/" + name + ".yaml");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.rfind("# " + name + ":", 0), 0u) << name; // shall say what the case is
    EXPECT_NE(text.find("# assumed:"), std::string::npos) << name;
  }
}

} // namespace
} // namespace psm::cases

namespace psm::cases {
namespace {

// Regression test (found by the fuzz target): a NUL or other control character in a case file
// shall be an error naming the file, line and column, not a hang in yaml-cpp.
TEST(CaseLoaderFile, ControlCharactersAreRejected) {
  const Registries reg{{"exact"}, {"auto"}};
  const std::string text =
      std::string("case: t\nsolve\x01") + '\0' + std::string("\0 method: auto\n");
  try {
    load_case_from_string(text, "cases/t.yaml", {}, reg);
    FAIL() << "no CaseError";
  } catch (const CaseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cases/t.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("line 2, column 6: control character 0x01"), std::string::npos) << what;
  }
}

// Regression test (found by the fuzz target): yaml-cpp 0.7 hangs on a document starting with
// ','; the loader shall reject it with the line and column instead.
TEST(CaseLoaderFile, DocumentStartingWithACommaIsRejected) {
  const Registries reg{{"exact"}, {"auto"}};
  for (const std::string text : {", Fig. 13-16\n", "# comment\n\n  , x\n", "!, x", "!!str , x",
                                 "&a , x", "case: t\n---\n, x", "-\n,\n\n))-"}) {
    try {
      load_case_from_string(text, "cases/t.yaml", {}, reg);
      FAIL() << "no CaseError for " << text;
    } catch (const CaseError& e) {
      const std::string what = e.what();
      EXPECT_TRUE(what.find("cannot start with ','") != std::string::npos ||
                  what.find("may not start with ','") != std::string::npos)
          << what;
      EXPECT_NE(std::string(e.what()).find("cases/t.yaml: "), std::string::npos) << e.what();
    }
  }
}

} // namespace
} // namespace psm::cases

namespace psm::cases {
namespace {

// Regression test (found by the fuzz target): invalid UTF-8 shall be an error naming the line
// and column, not a hang in yaml-cpp; valid multi-byte UTF-8 (in comments) is fine.
TEST(CaseLoaderFile, InvalidUtf8IsRejected) {
  const Registries reg{{"exact"}, {"auto"}};
  try {
    load_case_from_string("case: t\n# \xfd\x88\x88 x\n", "cases/t.yaml", {}, reg);
    FAIL() << "no CaseError";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2, column 3: not valid UTF-8"), std::string::npos)
        << e.what();
  }
  try {
    load_case_from_string("case: t\n# \xcf\x86 = 30\xc2\xb0\n", "cases/t.yaml", {}, reg);
  } catch (const CaseError& e) {
    EXPECT_EQ(std::string(e.what()).find("UTF-8"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace psm::cases

namespace psm::cases {
namespace {

// ---- inclusions (the stiffness-contrast hard case) ---------------------------------------------

std::string with_inclusion(const std::string& item) {
  return changed("model:\n", "inclusions:\n  - " + item + "\nmodel:\n");
}

// Requirement: an inclusion shall be read with its centre, radius and E; nu and rho default to
// the matrix's.
TEST(CaseLoaderInclusions, ReadWithDefaultsFromTheMatrix) {
  const CaseSpec s =
      load(with_inclusion("{center: [0.05, 0.1], radius: 0.02, youngs_modulus: 3.8e13}"));
  ASSERT_EQ(s.inclusions.size(), 1u);
  EXPECT_EQ(s.inclusions[0].center_x, 0.05);
  EXPECT_EQ(s.inclusions[0].radius, 0.02);
  const model::Material m = material_of_region(s, 1);
  EXPECT_EQ(m.youngs_modulus, 3.8e13);
  EXPECT_EQ(m.poissons_ratio, 0.23);
  EXPECT_EQ(m.density, 2500.0);
  EXPECT_EQ(material_of_region(s, 0).youngs_modulus, 38e9);
  EXPECT_EQ(region_materials(s).size(), 2u);
  EXPECT_THROW(material_of_region(s, 2), CaseError);
}

// Requirement: each bad inclusion shall be rejected naming the key, the value and the range.
TEST(CaseLoaderInclusions, BadValuesNameKeyValueAndRange) {
  expect_error(with_inclusion("{center: [0.05, 0.1], radius: -0.02, youngs_modulus: 3.8e13}"),
               "inclusions.0.radius", "-0.02", {"> 0"});
  expect_error(with_inclusion("{center: [0.05, 0.1], radius: 0.02, youngs_modulus: 0}"),
               "inclusions.0.youngs_modulus", "0", {"in (0, 1.0e+15]"});
  expect_error(with_inclusion("{center: [0.05, 0.1], youngs_modulus: 3.8e13}"),
               "inclusions.0.radius", "", {"missing required key"});
  expect_error(with_inclusion("{center: [0.05], radius: 0.02, youngs_modulus: 3.8e13}"),
               "inclusions.0.center", "[0.05]", {"2"});
  expect_error(
      with_inclusion(
          "{center: [0.05, 0.1], radius: 0.02, youngs_modulus: 3.8e13, poissons_ratio: 0.5}"),
      "inclusions.0.poissons_ratio", "0.5", {"plane-strain needs -1 < nu <= 0.4999"});
  expect_error(
      with_inclusion("{center: [0.05, 0.1], radius: 0.02, youngs_modulus: 3.8e13, density: -1}"),
      "inclusions.0.density", "-1", {"in (0, 1.0e+06]"});
}

// Requirement: inclusions shall be refused in a failure scene (elastic scenes only).
TEST(CaseLoaderInclusions, RefusedWithFailure) {
  std::string text = with_inclusion("{center: [0.05, 0.1], radius: 0.02, youngs_modulus: 3.8e13}");
  text.replace(text.find("  calibration: exact\n"), 20,
               "  calibration: exact\n  features: failure\n");
  text.replace(text.find("  method: auto"), 14, "  method: explicit");
  expect_error(text, "inclusions", "[{center: [0.05, 0.1], radius: 0.02, youngs_modulus: 3.8e13}]",
               {"elastic scenes only", "model.features = failure"});
}

} // namespace
} // namespace psm::cases
