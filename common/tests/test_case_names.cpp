// The name tables of the case's enumerations (common/model/names.h): each name stands for one
// enumerator and back, and a bad name is refused once, by the schema, with the file, the key,
// the value and the table's names.
#include "common/cases/case_spec.h"
#include "common/model/names.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

namespace psm::cases {
namespace {

/// Every enumerator 0 ... n - 1 has exactly one name, and the names are distinct.
template <class E> void expect_complete_table(std::size_t n) {
  const std::vector<std::string> names = model::all_names<E>();
  EXPECT_EQ(names.size(), n);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    const E e = static_cast<E>(i);
    const std::string name(model::name_of(e));
    ASSERT_TRUE(model::from_name<E>(name).has_value()) << name;
    EXPECT_EQ(*model::from_name<E>(name), e) << name;
  }
  EXPECT_FALSE(model::from_name<E>("no-such-name").has_value());
}

TEST(CaseNames, EveryTableNamesEachEnumeratorOnce) {
  expect_complete_table<model::PlaneState>(2);
  expect_complete_table<model::FlowRule>(2);
  expect_complete_table<model::Features>(2);
  expect_complete_table<model::Criterion>(2);
  expect_complete_table<model::ParticleStress>(4);
  expect_complete_table<model::Damping>(3);
  expect_complete_table<model::RateControl>(2);
  expect_complete_table<model::Cascade>(2);
  expect_complete_table<model::SolverMethod>(4);
  expect_complete_table<model::FailureLaw>(4);
  expect_complete_table<model::LinearSolver>(3);
  expect_complete_table<mesh::Renumbering>(3);
  expect_complete_table<Geometry::Kind>(5);
  expect_complete_table<CurveSpec::Kind>(2);
  expect_complete_table<HoleSpec::Kind>(3);
  expect_complete_table<Probe::Component>(3);
  expect_complete_table<Exact::StressComponent>(3);
}

TEST(CaseNames, ParseNameListsTheValidNames) {
  try {
    model::parse_name<model::Damping>("cundall", "damping");
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown damping 'cundall' (valid: local, viscous, none)");
  }
}

const std::string kCase = PSM_CASES_DIR "/five-distributions.yaml";

const Registries& registries() {
  static const Registries r{{"exact", "paper", "paper-fit8"}, {}};
  return r;
}

/// Loading kCase with key=value gives a CaseError naming the file, the key, the value and
/// every name of E's table.
template <class E> void expect_refused(const std::string& key, const std::string& value) {
  try {
    load_case(kCase, {{key, value}}, registries());
    ADD_FAILURE() << key << " = " << value << " loaded";
  } catch (const CaseError& e) {
    EXPECT_NE(e.file().find(kCase), std::string::npos) << e.what();
    EXPECT_EQ(e.key(), key);
    EXPECT_EQ(e.value(), value);
    std::string names;
    for (const std::string& n : model::all_names<E>())
      names += (names.empty() ? "" : ", ") + n;
    EXPECT_NE(std::string(e.what()).find("valid names: " + names), std::string::npos) << e.what();
  }
}

TEST(CaseNames, TheSchemaRefusesABadNameWithTheTable) {
  expect_refused<model::PlaneState>("material.plane_state", "plane-stres");
  expect_refused<model::FlowRule>("material.flow_rule", "tresca");
  expect_refused<model::Features>("model.features", "plasticity");
  expect_refused<model::Criterion>("model.criterion", "rankine");
  expect_refused<model::ParticleStress>("model.particle_stress", "average");
  expect_refused<model::Damping>("solver.explicit.damping", "cundall");
  expect_refused<model::RateControl>("loading.rate_control", "adaptive");
  expect_refused<model::Cascade>("loading.cascade", "dynamic");
  expect_refused<model::SolverMethod>("solver.method", "implicit");
  expect_refused<model::FailureLaw>("fem.failure_model", "drucker-prager");
  expect_refused<model::LinearSolver>("fem.linear_solver", "gmres");
  expect_refused<mesh::Renumbering>("particles.renumbering", "rcm");
  expect_refused<Geometry::Kind>("geometry.type", "circle");
  expect_refused<Exact::StressComponent>("exact.stress_component", "szz");
}

TEST(CaseNames, TheLoaderConvertsOnce) {
  const CaseSpec s = load_case(kCase,
                               {{"solver.explicit.damping", "viscous"},
                                {"material.flow_rule", "non-associated"},
                                {"particles.renumbering", "none"},
                                {"fem.linear_solver", "cg-amg"},
                                {"exact.stress_component", "sxy"}},
                               registries());
  EXPECT_EQ(s.solver.explicit_settings.damping, model::Damping::viscous);
  EXPECT_EQ(s.material.flow_rule, model::FlowRule::non_associated);
  EXPECT_EQ(s.particles.renumbering, mesh::Renumbering::none);
  EXPECT_EQ(s.fem.linear_solver, model::LinearSolver::cg_amg);
  EXPECT_EQ(s.exact.stress_component, Exact::StressComponent::sxy);
  EXPECT_EQ(s.solver.method, model::SolverMethod::automatic); // the default
}

} // namespace
} // namespace psm::cases
