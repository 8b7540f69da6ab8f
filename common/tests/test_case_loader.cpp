// The case loader: every error path names the file, the key, the value and the valid range or
// names; overrides, effective_yaml (the case files, sweeps, the schema: test_case_files.cpp).
#include "common/cases/case_spec.h"
#include "common/tests/case_loader_text.h"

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
using namespace psm::cases::testing;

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

// Requirement: loading.elastic_start shall be refused outside an explicit failure run under
// displacement control without loads, naming the key, the value and what it needs.
TEST(CaseLoaderCross, ElasticStartNeedsAnUnloadedDisplacementControlledFailureRun) {
  const std::string pulled = changed("loads:\n  - on: top\n    traction: [0, -1.0e6]\n",
                                     "loading:\n  duration: 0.01\n  elastic_start: 0.9\n");
  std::string failure = pulled;
  failure.replace(failure.find("model:\n  calibration: exact\n"), 28,
                  "model:\n  calibration: exact\n  features: failure\n");
  failure.replace(failure.find("  - on: bottom-left\n    ux: 0\n"), 30,
                  "  - on: bottom-left\n    ux: 0\n  - on: top\n    vy: 0.001\n");
  EXPECT_NO_THROW(load(failure));
  expect_error(pulled, "loading.elastic_start", "0.9", {"model.features = failure"});
  expect_error(failure + "loads:\n  - on: top\n    traction: [0, 1.0e6]\n", "loading.elastic_start",
               "0.9", {"without loads"});
  std::string shifted = failure;
  shifted.replace(shifted.find("uy: 0"), 5, "uy: 1e-6");
  expect_error(shifted, "loading.elastic_start", "0.9",
               {"start at 0", "boundary_conditions.0.uy = 1.0e-06"});
  std::string driven = failure;
  driven.replace(driven.find("method: auto"), 12, "method: event-driven");
  expect_error(driven, "loading.elastic_start", "0.9", {"solver.method auto or explicit"});
  std::string whole = failure;
  whole.replace(whole.find("elastic_start: 0.9"), 18, "elastic_start: 1");
  expect_error(whole, "loading.elastic_start", "1", {"[0, 1)"});
}

// Requirement: loading.cascade = sequential shall be refused without the servo's holds, naming
// the key, the value and the rate control it needs.
TEST(CaseLoaderCross, SequentialCascadeNeedsTheServo) {
  const std::string text = changed("solver:\n", "loading:\n  cascade: sequential\nsolver:\n");
  expect_error(text, "loading.cascade", "sequential", {"loading.rate_control = servo", "fixed"});
  std::string servo = text;
  servo.replace(servo.find("cascade: sequential"), 19,
                "cascade: sequential\n  rate_control: servo");
  EXPECT_NO_THROW(load(servo));
}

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

} // namespace
} // namespace psm::cases
