// Schemas, scene validation and its messages, --set overrides, registries and the plugin
// loader's failure cases. Messages are compared exactly: they are part of the interface.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "framework/core/error.hpp"
#include "framework/core/suggest.hpp"
#include "framework/io/parameters.hpp"
#include "framework/io/scene.hpp"
#include "framework/io/schema.hpp"
#include "framework/plugin/plugin_loader.hpp"
#include "framework/plugin/registry.hpp"
#include "tests/support/source_dir.hpp"

namespace xefg {
namespace {

Schema material_schema() {
  Schema s("linear elastic material");
  s.required_double("E", "Young's modulus", "Pa").positive();
  s.add_double("nu", 0.3, "Poisson's ratio", "1").range_exclusive_max(0.0, 0.5);
  s.add_string("model", "plane_stress", "2D model").choices({"plane_stress", "plane_strain"});
  return s;
}

SchemaAlternatives method_alternatives() {
  Schema efg("element-free Galerkin (moving least squares)");
  efg.add_double("dilation", 2.0, "support radius / nodal spacing", "1").range(1.0, 6.0);
  efg.add_int("order", 1, "MLS basis order").range(1, 2);
  Schema q4("bilinear quadrilaterals");
  q4.add_int("quadrature_order", 2, "Gauss points per direction").range(1, 5);
  return std::map<std::string, Schema>{{"efg", efg},
                                       {"fem-q4", q4},
                                       {"fem-q9", Schema("biquadratic quadrilaterals")},
                                       {"fem-t3", Schema("linear triangles")}};
}

SchemaAlternatives bc_alternatives() {
  Schema dirichlet("prescribed displacement");
  dirichlet.required_string("boundary", "boundary name");
  dirichlet.add_list("value", {0.0, 0.0}, "displacement", "m").length(2);
  Schema traction("prescribed traction");
  traction.required_string("boundary", "boundary name");
  traction.required_list("value", "traction", "Pa").length(2);
  return {{"dirichlet", dirichlet}, {"traction", traction}};
}

Schema scene_schema() {
  Schema s("test scene");
  s.add_int("dimension", 2, "spatial dimension").range(2, 3);
  s.add_section("material", material_schema(), "material constants");
  s.add_selector_section("method", "type", method_alternatives(), "discretisation method");
  s.add_selector_table_array("bc", "type", bc_alternatives(), "boundary conditions");
  s.add_string_list("plugins", {}, "plugin libraries to load");
  Schema output("output options");
  output.add_bool("vtk", false, "write VTK files");
  s.add_section("output", output, "what to write").optional();
  return s;
}

// The message of the InputError that validating text throws ("" if none is thrown).
std::string validation_error(const std::string& text, const Schema& schema = scene_schema()) {
  try {
    validate(schema, parse_scene_string(text, "scene.toml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string validation_error(const SceneSource& scene, const Schema& schema = scene_schema()) {
  try {
    validate(schema, scene);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* minimal_scene = R"(
[material]
E = 210e9

[method]
type = "efg"
)";

// --- suggestions ------------------------------------------------------------------------------

TEST(Suggest, NearestNameIsCloseOrNothing) {
  const std::vector<std::string> names{"dilation", "order", "type"};
  EXPECT_EQ(nearest_name("dilatoin", names), "dilation");  // transposition: one edit
  EXPECT_EQ(nearest_name("Dilation", names), "dilation");
  EXPECT_EQ(nearest_name("ordre", names), "order");
  EXPECT_EQ(nearest_name("zzz", names), "");
  EXPECT_EQ(nearest_name("E", {"G", "nu"}), "");
  EXPECT_EQ(did_you_mean_suffix("efgg", {"efg", "fem-q4"}), "; did you mean 'efg'?");
  EXPECT_EQ(edit_distance("abc", "acb"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

// --- defaults and values ----------------------------------------------------------------------

TEST(Scene, DefaultsAreFilledAndLocationsKept) {
  const Parameters p = validate(scene_schema(), parse_scene_string(minimal_scene, "scene.toml"));
  EXPECT_EQ(p.get_int("dimension"), 2);
  EXPECT_FALSE(p.given("dimension"));
  EXPECT_TRUE(p.has("dimension"));
  const Parameters& material = p.section("material");
  EXPECT_DOUBLE_EQ(material.get_double("E"), 210e9);
  EXPECT_DOUBLE_EQ(material.get_double("nu"), 0.3);
  EXPECT_EQ(material.get_string("model"), "plane_stress");
  EXPECT_EQ(material.where("E"), "scene.toml:3:5");
  EXPECT_EQ(material.where("nu"), "scene.toml");
  EXPECT_EQ(material.key_path("E"), "material.E");
  EXPECT_EQ(material.where(), "scene.toml:2:1");
  const Parameters& method = p.section("method");
  EXPECT_EQ(method.selected(), "efg");
  EXPECT_EQ(method.get_string("type"), "efg");
  EXPECT_DOUBLE_EQ(method.get_double("dilation"), 2.0);
  EXPECT_EQ(method.get_int("order"), 1);
  EXPECT_TRUE(p.table_array("bc").empty());
  EXPECT_FALSE(p.has("bc"));
  EXPECT_TRUE(p.get_string_list("plugins").empty());
  EXPECT_FALSE(p.has("output"));  // optional section, absent
  EXPECT_THROW(p.section("output"), Error);
}

TEST(Scene, IntegersAreAcceptedAsDoublesButNotTheReverse) {
  const Parameters p =
      validate(scene_schema(), parse_scene_string("[material]\nE = 210\n[method]\ntype = \"efg\"\n", "scene.toml"));
  EXPECT_DOUBLE_EQ(p.section("material").get_double("E"), 210.0);
  EXPECT_EQ(validation_error(std::string("dimension = 2.0\n") + minimal_scene),
            "scene.toml:1:13: key 'dimension' must be an integer, got floating-point number");
}

TEST(Scene, EmptyDocumentReportsEveryMissingRequiredKey) {
  EXPECT_EQ(validation_error(""),
            "scene.toml: missing required key 'material.E' (Young's modulus, Pa)\n"
            "scene.toml: missing required section [method] (discretisation method; type = one of "
            "efg, fem-q4, fem-q9, fem-t3)");
}

// --- every error message ----------------------------------------------------------------------

TEST(SceneErrors, UnknownKeySuggestsTheNearestName) {
  EXPECT_EQ(validation_error("[material]\nE = 1\n[method]\ntype = \"efg\"\ndilatoin = 2.5\n"),
            "scene.toml:5:1: unknown key 'dilatoin' in [method]; did you mean 'dilation'? "
            "(known: type, dilation, order)");
  EXPECT_EQ(validation_error(std::string("colour = 1\n") + minimal_scene),
            "scene.toml:1:1: unknown key 'colour' at top level (known: dimension, material, "
            "method, bc, plugins, output)");
}

TEST(SceneErrors, WrongType) {
  EXPECT_EQ(validation_error("[material]\nE = \"210e9\"\n[method]\ntype = \"efg\"\n"),
            "scene.toml:2:5: key 'material.E' must be a number (double), got string");
  EXPECT_EQ(validation_error("material = 3\n[method]\ntype = \"efg\"\n"),
            "scene.toml:1:12: key 'material' must be a table ([material]), got integer");
}

TEST(SceneErrors, OutOfRangeHonoursOpenBoundsAndUnits) {
  EXPECT_EQ(validation_error("[material]\nE = 1\nnu = 0.7\n[method]\ntype = \"efg\"\n"),
            "scene.toml:3:6: key 'material.nu' = 0.7 is out of range [0, 0.5)");
  EXPECT_EQ(validation_error("[material]\nE = 1\nnu = 0.5\n[method]\ntype = \"efg\"\n"),
            "scene.toml:3:6: key 'material.nu' = 0.5 is out of range [0, 0.5)");
  EXPECT_EQ(validation_error("[material]\nE = 1\nnu = 0\n[method]\ntype = \"efg\"\n"), "");
  EXPECT_EQ(validation_error("[material]\nE = -2\n[method]\ntype = \"efg\"\n"),
            "scene.toml:2:5: key 'material.E' = -2 is out of range (0, inf) Pa");
  EXPECT_EQ(validation_error("[material]\nE = 1\n[method]\ntype = \"efg\"\norder = 3\n"),
            "scene.toml:5:9: key 'method.order' = 3 is out of range [1, 2]");
}

TEST(SceneErrors, BadChoiceSuggestsTheNearest) {
  EXPECT_EQ(validation_error("[material]\nE = 1\nmodel = 'plane_stres'\n[method]\ntype = \"efg\"\n"),
            "scene.toml:3:9: key 'material.model' = 'plane_stres' is not one of plane_stress, "
            "plane_strain; did you mean 'plane_stress'?");
}

TEST(SceneErrors, MissingRequiredKey) {
  EXPECT_EQ(validation_error("[material]\nnu = 0.25\n[method]\ntype = \"efg\"\n"),
            "scene.toml: missing required key 'material.E' (Young's modulus, Pa)");
  EXPECT_EQ(validation_error("[material]\nE = 1\n[method]\ndilation = 2\n"),
            "scene.toml: missing required key 'method.type' (selects the method: one of efg, "
            "fem-q4, fem-q9, fem-t3)");
}

TEST(SceneErrors, UnknownComponentInASelector) {
  EXPECT_EQ(validation_error("[material]\nE = 1\n[method]\ntype = \"fem-q5\"\n"),
            "scene.toml:4:8: unknown method 'fem-q5'; known: efg, fem-q4, fem-q9, fem-t3; did you "
            "mean 'fem-q4'?");
  EXPECT_EQ(validation_error("[material]\nE = 1\n[method]\ntype = 4\n"),
            "scene.toml:4:8: key 'method.type' must be a string (one of efg, fem-q4, fem-q9, "
            "fem-t3), got integer");
}

TEST(SceneErrors, MalformedToml) {
  try {
    parse_scene_string("[material]\nE = = 1\n", "scene.toml");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "scene.toml:2:5: malformed TOML: Error while parsing value: could not determine "
              "value type");
  }
}

TEST(SceneErrors, SeveralProblemsAreAllReportedInSourceOrder) {
  EXPECT_EQ(validation_error("dimension = 7\n[material]\nE = 'x'\n[method]\ntype = \"efg\"\nordr = 1\n"),
            "scene.toml:1:13: key 'dimension' = 7 is out of range [2, 3]\n"
            "scene.toml:3:5: key 'material.E' must be a number (double), got string\n"
            "scene.toml:6:1: unknown key 'ordr' in [method]; did you mean 'order'? (known: type, "
            "dilation, order)");
}

// --- bad scenes on disk -----------------------------------------------------------------------

std::string bad_scene(const std::string& name) {
  return std::string(xefg::test::source_dir()) + "/tests/scenes/bad/" + name;
}

std::string file_error(const std::string& name) {
  try {
    validate(scene_schema(), parse_scene_file(bad_scene(name)));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneFiles, BadScenesFailWithFileLineAndKey) {
  EXPECT_EQ(file_error("unknown_key.toml"),
            bad_scene("unknown_key.toml") +
                ":7:1: unknown key 'dilatoin' in [method]; did you mean 'dilation'? (known: type, "
                "dilation, order)");
  EXPECT_EQ(file_error("wrong_type.toml"),
            bad_scene("wrong_type.toml") + ":3:5: key 'material.E' must be a number (double), got string");
  EXPECT_EQ(file_error("out_of_range.toml"),
            bad_scene("out_of_range.toml") + ":4:6: key 'material.nu' = 0.7 is out of range [0, 0.5)");
  EXPECT_EQ(file_error("unknown_component.toml"),
            bad_scene("unknown_component.toml") +
                ":6:8: unknown method 'fem-q5'; known: efg, fem-q4, fem-q9, fem-t3; did you mean "
                "'fem-q4'?");
  const std::string malformed = file_error("malformed.toml");
  EXPECT_EQ(malformed.rfind(bad_scene("malformed.toml") + ":4:", 0), 0u) << malformed;
  EXPECT_NE(malformed.find(": malformed TOML: Error while parsing array"), std::string::npos) << malformed;
}

TEST(SceneFiles, MissingFileIsNamed) {
  EXPECT_EQ(file_error("no_such_scene.toml"), "scene file '" + bad_scene("no_such_scene.toml") + "': no such file");
}

// --- --set overrides --------------------------------------------------------------------------

TEST(Overrides, NumbersStringsBoolsAndNewTables) {
  SceneSource scene = parse_scene_string(minimal_scene, "scene.toml");
  apply_override(scene, "method.order=2");               // new key in an existing table
  apply_override(scene, "material.nu = 0.25");           // number, spaces around '='
  apply_override(scene, "material.model=plane_strain");  // unquoted text is a string
  apply_override(scene, "output.vtk=true");              // new table, bool
  apply_override(scene, "plugins=[\"a.so\", 'b.so']");
  const Parameters p = validate(scene_schema(), scene);
  EXPECT_EQ(p.section("method").get_int("order"), 2);
  EXPECT_DOUBLE_EQ(p.section("material").get_double("nu"), 0.25);
  EXPECT_EQ(p.section("material").get_string("model"), "plane_strain");
  ASSERT_TRUE(p.has("output"));
  EXPECT_TRUE(p.section("output").get_bool("vtk"));
  EXPECT_EQ(p.get_string_list("plugins"), (std::vector<std::string>{"a.so", "b.so"}));
  EXPECT_EQ(p.section("material").where("nu"), "--set material.nu = 0.25");
  EXPECT_EQ(p.section("material").where("E"), "scene.toml:3:5");
  EXPECT_EQ(p.section("output").where(), "--set output.vtk=true");
}

TEST(Overrides, SelectorCanBeSwitched) {
  SceneSource scene = parse_scene_string(minimal_scene, "scene.toml");
  apply_override(scene, "method.type=fem-q4");
  const Parameters p = validate(scene_schema(), scene);
  EXPECT_EQ(p.section("method").selected(), "fem-q4");
  EXPECT_EQ(p.section("method").get_int("quadrature_order"), 2);
}

TEST(Overrides, ErrorsInOverriddenValuesNameTheOverride) {
  SceneSource scene = parse_scene_string(minimal_scene, "scene.toml");
  apply_override(scene, "method.dilation=0.5");
  EXPECT_EQ(validation_error(scene), "--set method.dilation=0.5: key 'method.dilation' = 0.5 is out of range [1, 6]");
  SceneSource typo = parse_scene_string(minimal_scene, "scene.toml");
  apply_override(typo, "method.dilatoin=3");
  EXPECT_EQ(validation_error(typo),
            "--set method.dilatoin=3: unknown key 'dilatoin' in [method]; did you mean "
            "'dilation'? (known: type, dilation, order)");
  SceneSource text = parse_scene_string(minimal_scene, "scene.toml");
  apply_override(text, "material.E=1e");  // not TOML: a string, which the schema rejects
  EXPECT_EQ(validation_error(text), "--set material.E=1e: key 'material.E' must be a number (double), got string");
}

TEST(Overrides, MalformedAssignmentsAreRejected) {
  SceneSource scene = parse_scene_string(minimal_scene, "scene.toml");
  const auto message = [&](const std::string& assignment) {
    try {
      apply_override(scene, assignment);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message("method.dilation"), "--set method.dilation: expected key.path=value");
  EXPECT_EQ(message("=3"), "--set =3: missing key before '='");
  EXPECT_EQ(message("method.dilation="),
            "--set method.dilation=: missing value after '=' (write key=\"\" for an empty string)");
  EXPECT_EQ(message("method..dilation=2"), "--set method..dilation=2: invalid key path 'method..dilation'");
  EXPECT_EQ(message("material.E.x=2"), "--set material.E.x=2: 'material.E' is a floating-point number, not a table");
  const std::string array = message("method.dilation=[1, 2");
  EXPECT_EQ(array.rfind("--set method.dilation=[1, 2: malformed value: ", 0), 0u) << array;
  EXPECT_EQ(message("material.model=\"plane"),
            "--set material.model=\"plane: malformed value: "
            "Error while parsing string: encountered end-of-file");
}

TEST(Overrides, IndexedEntriesOfTableArrays) {
  SceneSource scene = parse_scene_string(std::string(minimal_scene) + R"(
[[bc]]
type = "dirichlet"
boundary = "left"

[[bc]]
type = "traction"
boundary = "right"
value = [1.0, 0.0]
)",
                                         "scene.toml");
  apply_override(scene, "bc[1].value=[2.5, 0]");
  apply_override(scene, "bc[1].value[1]=0.125");
  apply_override(scene, "bc[0].boundary=bottom");
  const Parameters p = validate(scene_schema(), scene);
  EXPECT_EQ(p.table_array("bc")[1].get_list("value"), (std::vector<double>{2.5, 0.125}));
  EXPECT_EQ(p.table_array("bc")[0].get_string("boundary"), "bottom");
  const auto message = [&](const std::string& assignment) {
    try {
      apply_override(scene, assignment);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message("bc[2].value=1"), "--set bc[2].value=1: 'bc' has 2 entries; there is no [2]");
  EXPECT_EQ(message("bc[0].value[0]=1"),
            "--set bc[0].value[0]=1: 'bc[0].value' is not in the scene (an index needs an "
            "existing array)");
  EXPECT_EQ(message("material[0].E=1"), "--set material[0].E=1: 'material' is a table, not an array");
  // A failed override changes nothing.
  EXPECT_EQ(message("extra.list[0]=1"),
            "--set extra.list[0]=1: 'extra.list' is not in the scene (an index needs an existing "
            "array)");
  EXPECT_FALSE(scene.table.contains("extra"));
}

TEST(Overrides, CopiesKeepSourceLocations) {
  SceneSource scene = parse_scene_string(minimal_scene, "scene.toml");
  apply_override(scene, "method.order=2");
  const SceneSource copy = scene;  // toml++ copies drop locations; SceneSource re-parses
  const Parameters p = validate(scene_schema(), copy);
  EXPECT_EQ(p.section("material").where("E"), "scene.toml:3:5");
  EXPECT_EQ(p.section("method").where("order"), "--set method.order=2");
  EXPECT_EQ(p.section("method").get_int("order"), 2);
}

// --- selector sections and table arrays -------------------------------------------------------

TEST(Scene, TableArraysEachSelectTheirSchema) {
  const std::string text = std::string(minimal_scene) + R"(
[[bc]]
type = "dirichlet"
boundary = "left"

[[bc]]
type = "traction"
boundary = "right"
value = [1e6, 0]
)";
  const Parameters p = validate(scene_schema(), parse_scene_string(text, "scene.toml"));
  const auto& bcs = p.table_array("bc");
  ASSERT_EQ(bcs.size(), 2u);
  EXPECT_EQ(bcs[0].selected(), "dirichlet");
  EXPECT_EQ(bcs[0].get_list("value"), (std::vector<double>{0.0, 0.0}));  // default
  EXPECT_EQ(bcs[1].selected(), "traction");
  EXPECT_EQ(bcs[1].get_string("boundary"), "right");
  EXPECT_EQ(bcs[1].get_list("value"), (std::vector<double>{1e6, 0.0}));
  EXPECT_EQ(bcs[1].path(), "bc[1]");
  EXPECT_EQ(bcs[1].where(), "scene.toml:12:1");
  EXPECT_EQ(bcs[1].where("value"), "scene.toml:15:9");
  EXPECT_TRUE(p.has("bc"));

  const std::string bad = std::string(minimal_scene) + R"(
[[bc]]
type = "traction"
boundary = "right"
valeu = [1, 0]

[[bc]]
type = "dirichlet"
boundary = "left"
value = [1, 2, 3]
)";
  EXPECT_EQ(validation_error(bad),
            "scene.toml:11:1: unknown key 'valeu' in [bc[0]]; did you mean 'value'? (known: type, "
            "boundary, value)\n"
            "scene.toml:16:9: key 'bc[1].value' must have 2 entries, got 3\n"
            "scene.toml: missing required key 'bc[0].value' (traction, Pa)");
  EXPECT_EQ(validation_error(std::string(minimal_scene) + "[[bc]]\ntype = \"dirichlet\"\nboundary = 'l'\n"
                                                          "value = [0, 'x']\n"),
            "scene.toml:10:13: key 'bc[0].value[1]' must be a number (double), got string");
  EXPECT_EQ(validation_error(std::string("bc = 3\n") + minimal_scene),
            "scene.toml:1:6: key 'bc' must be an array of tables ([[bc]]), got integer");
}

TEST(Scene, InlineTablesAndDefaultSelection) {
  Schema s;
  Schema fine("fine");
  fine.add_int("n", 10, "cells per side").positive();
  s.add_selector_section("mesh", "kind", {{"fine", fine}, {"coarse", Schema("coarse")}}, "mesh")
      .default_selection("fine");
  const Parameters defaulted = validate(s, parse_scene_string("", "scene.toml"));
  EXPECT_EQ(defaulted.section("mesh").selected(), "fine");
  EXPECT_EQ(defaulted.section("mesh").get_int("n"), 10);
  EXPECT_FALSE(defaulted.section("mesh").given("kind"));
  const Parameters inline_table = validate(s, parse_scene_string("mesh = { n = 4 }", "scene.toml"));
  EXPECT_EQ(inline_table.section("mesh").get_int("n"), 4);
  EXPECT_EQ(validation_error("mesh = { kind = 'coarse', n = 4 }", s),
            "scene.toml:1:27: unknown key 'n' in [mesh] (known: kind)");
}

// --- Parameters -------------------------------------------------------------------------------

TEST(Parameters, ProgrammingErrorsThrowError) {
  const Parameters p = validate(scene_schema(), parse_scene_string(minimal_scene, "scene.toml"));
  EXPECT_THROW(p.get_double("dimension"), Error);  // an int
  EXPECT_THROW(p.get_int("dimensoin"), Error);     // not in the schema
  try {
    p.section("method").get_double("dilatoin");
  } catch (const InputError&) {
    FAIL() << "a programming error must not look like an input error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'dilation'?"), std::string::npos) << e.what();
  }
  EXPECT_THROW(p.section("bc"), Error);
  EXPECT_THROW(p.table_array("material"), Error);
  try {
    p.section("material").fail("E", "is too stiff for this test");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "scene.toml:3:5: key 'material.E' is too stiff for this test");
  }
}

TEST(Parameters, JsonEchoesGivenAndDefaultedValues) {
  const nlohmann::json j = validate(scene_schema(), parse_scene_string(minimal_scene, "scene.toml")).to_json();
  EXPECT_EQ(j["dimension"], 2);
  EXPECT_EQ(j["material"]["E"], 210e9);
  EXPECT_EQ(j["material"]["model"], "plane_stress");
  EXPECT_EQ(j["method"]["type"], "efg");
  EXPECT_EQ(j["method"]["dilation"], 2.0);
  EXPECT_FALSE(j.contains("output"));
  EXPECT_FALSE(j.contains("bc"));
}

// --- schema -----------------------------------------------------------------------------------

TEST(Schema, DescribeListsNamesDefaultsRangesAndUnits) {
  const std::string text = scene_schema().describe();
  EXPECT_NE(text.find("dimension (int, default 2, range [2, 3]): spatial dimension"), std::string::npos) << text;
  EXPECT_NE(text.find("  E (double, required, range (0, inf), units Pa): Young's modulus"), std::string::npos) << text;
  EXPECT_NE(text.find("nu (double, default 0.3, range [0, 0.5), units 1): Poisson's ratio"), std::string::npos);
  EXPECT_NE(text.find("model (string, default 'plane_stress', one of plane_stress, plane_strain)"), std::string::npos);
  EXPECT_NE(text.find("[method] (required section, selected by type = efg | fem-q4 | fem-q9 | fem-t3)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  type = \"efg\": element-free Galerkin (moving least squares)"), std::string::npos);
  EXPECT_NE(text.find("    dilation (double, default 2, range [1, 6], units 1): support radius / "
                      "nodal spacing"),
            std::string::npos);
  EXPECT_NE(text.find("[[bc]] (array of tables, optional, selected by type"), std::string::npos);
  EXPECT_NE(text.find("value (list of double, default [0, 0], 2 entries, units m)"), std::string::npos) << text;
  EXPECT_NE(text.find("[output] (optional section): what to write"), std::string::npos);
}

TEST(Schema, JsonCarriesTheSameInformation) {
  const nlohmann::json j = scene_schema().to_json();
  const auto& material = j["parameters"][1];
  EXPECT_EQ(material["name"], "material");
  const auto& nu = material["schema"]["parameters"][1];
  EXPECT_EQ(nu["name"], "nu");
  EXPECT_EQ(nu["default"], 0.3);
  EXPECT_EQ(nu["max"], 0.5);
  EXPECT_EQ(nu["max_exclusive"], true);
  EXPECT_EQ(nu["units"], "1");
  EXPECT_TRUE(j["parameters"][2]["alternatives"].contains("fem-q4"));
}

TEST(Schema, InconsistentDeclarationsAreProgrammingErrors) {
  Schema s;
  s.add_double("x", 1.0, "x");
  EXPECT_THROW(s.add_double("x", 2.0, "again"), Error);
  EXPECT_THROW(s.add_double("y", 7.0, "default outside").range(0.0, 1.0), Error);
  EXPECT_THROW(s.add_string("m", "c", "default not a choice").choices({"a", "b"}), Error);
  EXPECT_THROW(s.add_bool("b", true, "no range on bools").range(0.0, 1.0), Error);
  EXPECT_THROW(s.add_double("a.b", 1.0, "dotted name"), Error);
}

// --- registries -------------------------------------------------------------------------------

using TestFactory = std::function<int(const Parameters&)>;

TEST(Registry, UnknownNamesListTheKnownOnes) {
  Registry<TestFactory> approximations("approximation");
  Schema efg;
  efg.add_double("dilation", 2.0, "support radius / nodal spacing", "1").range(1.0, 6.0);
  approximations.add("fem-q4", "bilinear quadrilaterals", Schema(), [](const Parameters&) { return 4; });
  approximations.add("efg", "moving least squares (EFG)", efg, [](const Parameters&) { return 1; });
  EXPECT_EQ(approximations.names(), (std::vector<std::string>{"efg", "fem-q4"}));
  EXPECT_TRUE(approximations.contains("efg"));
  EXPECT_FALSE(approximations.contains("efgg"));
  EXPECT_EQ(approximations.kind(), "approximation");
  EXPECT_EQ(approximations.get("efg").description, "moving least squares (EFG)");
  EXPECT_EQ(approximations.get("efg").schema.description(), "moving least squares (EFG)");
  try {
    approximations.get("efgg");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "unknown approximation 'efgg'; known: efg, fem-q4; did you mean 'efg'?");
  }
  EXPECT_THROW(approximations.add("efg", "again", Schema(), nullptr), Error);

  // The registry as the alternatives of a scene section, including entries added later.
  Schema scene;
  scene.add_selector_section("method", "type", approximations.alternatives(), "method");
  approximations.add("sph", "smoothed particle hydrodynamics", Schema(), [](const Parameters&) { return 7; });
  EXPECT_EQ(validation_error("[method]\ntype = 'efgg'\n", scene),
            "scene.toml:2:8: unknown approximation 'efgg'; known: efg, fem-q4, sph; did you mean 'efg'?");
  const Parameters p = validate(scene, parse_scene_string("[method]\ntype = 'sph'\n", "scene.toml"));
  const Parameters& method = p.section("method");
  EXPECT_EQ(approximations.get(method.selected()).factory(method), 7);
  const Parameters q = validate(scene, parse_scene_string("[method]\ntype = 'efg'\ndilation = 3\n", "s.toml"));
  EXPECT_DOUBLE_EQ(q.section("method").get_double("dilation"), 3.0);

  Registry<TestFactory> empty("quadrature");
  EXPECT_THROW(
      {
        try {
          empty.get("gauss");
        } catch (const InputError& e) {
          EXPECT_EQ(std::string(e.what()), "unknown quadrature 'gauss'; none are registered");
          throw;
        }
      },
      InputError);
}

// --- plugin loader (the no-entry-point and ABI-mismatch cases with real plugins are in
// tests/plugin/) --------------------------------------------------------------------------------

// load_plugin only passes the registries through to a plugin; these cases fail before any
// plugin code runs, so a stand-in reference is never used.
Registries& unused_registries() {
  alignas(std::max_align_t) static unsigned char storage[64];
  return *reinterpret_cast<Registries*>(storage);
}

std::string plugin_error(const std::filesystem::path& lib) {
  try {
    load_plugin(lib, unused_registries());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PluginLoader, MissingFile) {
  EXPECT_EQ(plugin_error("/no/such/dir/libmissing.so"), "plugin '/no/such/dir/libmissing.so': no such file");
}

TEST(PluginLoader, NotASharedLibrary) {
  const auto path = std::filesystem::temp_directory_path() / "xefg_test_not_a_plugin.so";
  {
    std::ofstream out(path, std::ios::binary);
    out << "this is not an ELF file, just some garbage bytes \x01\x02\x03";
  }
  const std::string message = plugin_error(path);
  std::filesystem::remove(path);
  const std::string prefix = "plugin '" + path.string() + "' could not be loaded: ";
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << message;
  // dlerror() names the file and the reason ("invalid ELF header", "file too short").
  EXPECT_NE(message.find(path.string() + ": ", prefix.size()), std::string::npos) << message;
}

TEST(PluginLoader, SharedLibraryWithoutEntryPoints) {
  // libm is a real shared library, but not an xefg plugin.
  Dl_info info{};
  double (*cosine)(double) = &::cos;
  if (dladdr(reinterpret_cast<void*>(cosine), &info) == 0 || info.dli_fname == nullptr ||
      std::string(info.dli_fname).find("libm") == std::string::npos)
    GTEST_SKIP() << "cannot locate libm";
  const std::string lib = info.dli_fname;
  EXPECT_EQ(plugin_error(lib), "plugin '" + lib +
                                   "' has no entry point 'xefg_plugin_abi_version' (is it an xefg plugin? it must "
                                   "export extern \"C\" int xefg_plugin_abi_version() and extern \"C\" void "
                                   "xefg_plugin_register(xefg::Registries*))");
  EXPECT_TRUE(loaded_plugins().empty());
}

}  // namespace
}  // namespace xefg
