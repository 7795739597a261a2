// The adaptivity registries (adaptivity/register_adaptivity): the built-in estimators, markers
// and strategies are found by name; the [adaptivity] section built from them refuses an unknown
// estimator, marker or strategy at its line with did-you-mean, takes the keys of an entry
// registered after the section was built, and the components read from a
// section carry its keys (a marker's theta, the recovery's projection, the relocation's
// options), and the residual estimator refuses a meshfree method on the estimator key.
// Oracles: marks and η² of the typed examples below, and recovery_estimate called directly.
#include <gtest/gtest.h>

#include <string>

#include "adaptivity/estimate/error_estimator.hpp"
#include "adaptivity/estimate/recovery_estimator.hpp"
#include "adaptivity/loop/adaptivity_section.hpp"
#include "adaptivity/register_adaptivity.hpp"
#include "framework/approx/lagrange_fe.hpp"
#include "framework/core/error.hpp"
#include "framework/io/scene.hpp"
#include "tests/support/unit_square_mesh.hpp"

namespace xefg {
namespace {

const Registries& adaptivity_registries() {
  static const Registries r = [] {
    Registries out;
    register_adaptivity(out);
    return out;
  }();
  return r;
}

/// The scene `[adaptivity]` + body, validated by the registries' section schema.
Parameters adaptivity_scene(const std::string& body) {
  Schema top("test scene");
  add_adaptivity_section(top, adaptivity_registries());
  return validate(top, parse_scene_string("[adaptivity]\n" + body, "scene.toml"));
}

std::string input_error_of(const std::string& body) {
  try {
    adaptivity_scene(body);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(AdaptivityRegistry, TheBuiltInsAreRegisteredByName) {
  const Registries& r = adaptivity_registries();
  EXPECT_EQ(r.error_estimators.names(), (std::vector<std::string>{"recovery", "residual"}));
  EXPECT_EQ(r.markers.names(), (std::vector<std::string>{"dorfler", "maximum"}));
  EXPECT_EQ(r.adaptive_strategies.names(), (std::vector<std::string>{"h", "r", "uniform"}));
  EXPECT_NE(r.error_estimators.get("recovery").schema.find("recovery_projection"), nullptr);
  EXPECT_NE(r.markers.get("dorfler").schema.find("theta"), nullptr);
  EXPECT_NE(r.adaptive_strategies.get("r").schema.find("sweeps"), nullptr);
  EXPECT_THROW((void)r.error_estimators.get("recovry"), InputError);
}

TEST(AdaptivityRegistry, UnknownNamesAreInputErrorsAtTheirKeyWithDidYouMean) {
  const std::string estimator = input_error_of("strategy = \"h\"\nestimator = \"recovry\"\n");
  EXPECT_NE(estimator.find("scene.toml:3:"), std::string::npos) << estimator;
  EXPECT_NE(estimator.find("key 'estimator': unknown error estimator 'recovry'; known: recovery, residual; did you "
                           "mean 'recovery'?"),
            std::string::npos)
      << estimator;
  const std::string marker = input_error_of("marking = \"dorfer\"\n");
  EXPECT_NE(marker.find("key 'adaptivity.marking' = 'dorfer'"), std::string::npos) << marker;
  EXPECT_NE(marker.find("did you mean 'dorfler'?"), std::string::npos) << marker;
  const std::string strategy = input_error_of("strategy = \"unifrm\"\n");
  EXPECT_NE(strategy.find("key 'adaptivity.strategy' = 'unifrm'"), std::string::npos) << strategy;
  EXPECT_NE(strategy.find("did you mean 'uniform'?"), std::string::npos) << strategy;
  const std::string key = input_error_of("thetta = 0.5\n");
  EXPECT_NE(key.find("did you mean 'theta'?"), std::string::npos) << key;
  // Each estimator's own keys belong to it: the residual estimator takes no recovery degree.
  const std::string foreign = input_error_of("estimator = \"residual\"\nrecovery_degree = 1\n");
  EXPECT_NE(foreign.find("unknown key 'recovery_degree' in [adaptivity]"), std::string::npos) << foreign;
}

// An estimator registered after the scene schema was built (as a plugin's is) is selectable,
// with its own key, and its key is no other estimator's.
TEST(AdaptivityRegistry, AnEstimatorRegisteredLaterBringsItsKeys) {
  Registries r;
  register_adaptivity(r);
  Schema top("test scene");
  add_adaptivity_section(top, r);
  Schema own;
  own.add_int("edge_points", 2, "Gauss points per edge").range(1, 4);
  r.error_estimators.add("late", "registered after the schema", std::move(own),
                         [](const Parameters& p) -> std::unique_ptr<ErrorEstimator> {
                           RecoveryOptions o;
                           o.degree = p.get_int_as<int>("edge_points") - 2;
                           return std::make_unique<RecoveryEstimator>(o);
                         });
  const Parameters p =
      validate(top, parse_scene_string("[adaptivity]\nestimator = \"late\"\nedge_points = 3\n", "s.toml"));
  EXPECT_EQ(p.section("adaptivity").get_int("edge_points"), 3);
  EXPECT_EQ(p.section("adaptivity").get_double("theta"), 0.3);
  EXPECT_THROW(validate(top, parse_scene_string("[adaptivity]\nedge_points = 3\n", "s.toml")), InputError);
}

TEST(AdaptivityRegistry, TodaysKeysValidateWithTheirDefaults) {
  const Parameters p = adaptivity_scene("strategy = \"r\"\nsweeps = 20\nrecovery_degree = 1\n");
  const Parameters& a = p.section("adaptivity");
  EXPECT_EQ(a.get_string("estimator"), "recovery");
  EXPECT_EQ(a.get_string("marking"), "dorfler");
  EXPECT_EQ(a.get_double("theta"), 0.3);
  EXPECT_EQ(a.get_int("sweeps"), 20);
  EXPECT_EQ(a.get_double("relaxation"), 0.5);
  EXPECT_EQ(a.get_string("recovery_projection"), "consistent");
  EXPECT_EQ(a.get_int("max_cycles"), 8);
  EXPECT_EQ(adaptivity_scene("").section("adaptivity").get_string("strategy"), "none");
}

TEST(AdaptivityRegistry, TheMarkerAndStrategyReadFromASectionMarkAsTheirRules) {
  const std::vector<double> eta2{1.0, 8.0, 0.5, 4.0, 2.0};  // Σ = 15.5
  const MethodInfo t3 = fem_method("fem-t3");
  const auto read = [&](const std::string& body) {
    return read_adaptivity(adaptivity_registries(), adaptivity_scene(body).section("adaptivity"), t3, {});
  };
  // Dörfler θ = 0.8 needs 12.4: 8 + 4 + 2. The maximum rule on η = 1, 4, 0.5, 3: θ = 0.5 marks
  // every η ≥ 2, θ = 0.9 every η ≥ 3.6.
  EXPECT_EQ(read("strategy = \"h\"\ntheta = 0.8\n").marker->mark(eta2), (std::vector<char>{0, 1, 0, 1, 1}));
  const std::vector<double> squares{1.0, 16.0, 0.25, 9.0};
  EXPECT_EQ(read("strategy = \"h\"\nmarking = \"maximum\"\ntheta = 0.5\n").marker->mark(squares),
            (std::vector<char>{0, 1, 0, 1}));
  EXPECT_EQ(read("strategy = \"h\"\nmarking = \"maximum\"\ntheta = 0.9\n").marker->mark(squares),
            (std::vector<char>{0, 1, 0, 0}));
  ErrorEstimate estimate;
  estimate.cell_eta2 = eta2;
  const AdaptivityOptions h = read("strategy = \"h\"\ntheta = 0.5\n");
  EXPECT_EQ(h.strategy->name(), "h");
  EXPECT_EQ(h.strategy->mark(estimate, *h.marker), (std::vector<char>{0, 1, 0, 0, 0}));
  const AdaptivityOptions uniform = read("strategy = \"uniform\"\n");
  EXPECT_EQ(uniform.strategy->mark(estimate, *uniform.marker), (std::vector<char>(5, 1)));
  const AdaptivityOptions r = read("strategy = \"r\"\n");
  EXPECT_EQ(r.strategy->mark(estimate, *r.marker), (std::vector<char>(5, 0)));
  EXPECT_EQ(h.echo["theta"].get<double>(), 0.5);
}

TEST(AdaptivityRegistry, TheResidualEstimatorRefusesAMeshfreeMethodOnTheEstimatorKey) {
  MethodInfo efg = fem_method("fem-t3");
  efg.name = "efg";
  efg.mesh_free = true;
  const Parameters p = adaptivity_scene("strategy = \"h\"\nestimator = \"residual\"\n");
  try {
    (void)read_adaptivity(adaptivity_registries(), p.section("adaptivity"), efg, {});
    ADD_FAILURE() << "the residual estimator took a meshfree method";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("key 'adaptivity.estimator'"), std::string::npos) << what;
    EXPECT_NE(what.find("Lagrange FE"), std::string::npos) << what;
  }
  EXPECT_EQ(read_adaptivity(adaptivity_registries(), p.section("adaptivity"), fem_method("fem-t3"), {})
                .estimator->refusal(fem_method("fem-t3")),
            "");
  EXPECT_EQ(RecoveryEstimator(RecoveryOptions{}).refusal(efg), "") << "the recovery serves any method";
}

// A linear stress on a T3 mesh (u quadratic): the registered recovery estimator built from a
// section gives recovery_estimate's η² for the section's projection, bit for bit, and the two
// projections differ (so the key reaches the estimator).
TEST(AdaptivityRegistry, TheRegisteredRecoveryEstimatorTakesTheSectionsProjection) {
  const Mesh<2> mesh = test::unit_square_mesh(0.25);
  Vector c(2 * mesh.n_nodes());
  for (Index i = 0; i < mesh.n_nodes(); ++i) {
    const Vec<2>& x = mesh.nodes[static_cast<std::size_t>(i)];
    c.segment<2>(2 * i) = Vec<2>(x[0] * x[0] + 0.5 * x[1] * x[1], x[0] * x[1]);
  }
  const LagrangeFE<2> fe(mesh);
  const DofMap dofs(mesh.n_nodes(), 2);
  const Field<2> field(fe, dofs, c);
  const auto scheme = MeshGauss<2>::with_points_per_direction(mesh, 3);
  ElasticityProblem<2> problem;
  problem.material = IsotropicElastic{2.0, 0.25};
  const MethodInfo t3 = fem_method("fem-t3");
  const EstimatorInput input{mesh, field, scheme, problem, t3, ElasticModel::PlaneStress};
  double totals[2] = {0.0, 0.0};
  int k = 0;
  for (const char* projection : {"consistent", "lumped"}) {
    const Parameters p =
        adaptivity_scene(std::string("recovery_degree = 1\nrecovery_projection = \"") + projection + "\"\n");
    const auto estimator = adaptivity_registries().error_estimators.get("recovery").factory(p.section("adaptivity"));
    const ErrorEstimate via_registry = estimator->estimate(input);
    const ErrorEstimate direct =
        recovery_estimate(mesh, field, scheme, ElasticModel::PlaneStress, problem.material, {1, projection});
    EXPECT_EQ(via_registry.total2, direct.total2) << projection;
    EXPECT_EQ(via_registry.energy2, direct.energy2) << projection;
    EXPECT_EQ(via_registry.cell_eta2, direct.cell_eta2) << projection;
    totals[k++] = via_registry.total2;
  }
  EXPECT_GT(totals[0], 0.0);
  EXPECT_NE(totals[0], totals[1]);
}

}  // namespace
}  // namespace xefg
