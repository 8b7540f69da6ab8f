// The case loader on the real case files under cases/, sweeps, the schema's description, the
// displacement-control, FEM and inclusion keys, and inputs the fuzz target found.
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
