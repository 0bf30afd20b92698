#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "test_util.hpp"

using namespace sylva;
using namespace sylva::lsystem;
using sylva::lsystem::test::derived;
using sylva::lsystem::test::error_of;
using sylva::lsystem::test::grammar;

namespace {
std::string parse_error(const std::string& text, const ParseOptions& options = {}) {
  return error_of([&] { grammar(text, options); });
}
}  // namespace

TEST(Parser, SettingsAndSections) {
  const Grammar g = grammar(
      "# a comment line\n"
      "derivation length: 3   # trailing comment\n"
      "angle: 22.5\n"
      "length: 0.5\n"
      "diameter: 0.02\n"
      "sides: 8\n"
      "tropism: 0, 0, -2, 0.1\n"
      "axiom: A\n"
      "A -> B\n"
      "homomorphism:\n"
      "maximum depth: 4\n"
      "B -> F\n"
      "decomposition:\n"
      "maximum depth: 2\n"
      "C -> D\n"
      "productions:\n"
      "B -> C\n");
  EXPECT_EQ(g.derivation_length, 3);
  EXPECT_EQ(g.turtle.angle_deg, 22.5);
  EXPECT_EQ(g.turtle.length, 0.5);
  EXPECT_EQ(g.turtle.diameter, 0.02);
  EXPECT_EQ(g.turtle.sides, 8);
  EXPECT_EQ(g.turtle.tropism, Vec3(0, 0, -1));  // normalised
  EXPECT_EQ(g.turtle.elasticity, 0.1);
  EXPECT_EQ(g.productions.productions.size(), 2u);
  EXPECT_EQ(g.homomorphism.productions.size(), 1u);
  EXPECT_EQ(g.homomorphism.max_depth, 4);
  EXPECT_EQ(g.decomposition.productions.size(), 1u);
  EXPECT_EQ(g.decomposition.max_depth, 2);
  EXPECT_EQ(g.productions.productions[1].where.to_string(), "t.lsys:17");
  EXPECT_EQ(g.productions.productions[1].text, "B -> C");
}

TEST(Parser, DefaultsWithoutSettings) {
  const Grammar g = grammar("axiom: F");
  EXPECT_EQ(g.derivation_length, 1);
  EXPECT_EQ(g.turtle.angle_deg, 90);
  EXPECT_EQ(g.turtle.length, 1);
  EXPECT_EQ(g.turtle.diameter, 0.1);
  EXPECT_EQ(g.turtle.sides, 6);
  EXPECT_EQ(g.turtle.elasticity, 0);
}

TEST(Parser, ModuleNamesSplitByLongestDeclaredName) {
  // Undeclared letters are one module each; declared names match longest first.
  EXPECT_EQ(derived("derivation length: 0\nmodule: Ap, Apex\naxiom: ApexApAB(1)"), "ApexApAB(1)");
  const Grammar g = grammar("derivation length: 0\nmodule: Ap, Apex\naxiom: ApexApAB(1)");
  EXPECT_EQ(derive(g).size(), 4u);
  EXPECT_EQ(derive(grammar("derivation length: 0\naxiom: FFF")).size(), 3u);
  // The declaration may come after its use.
  EXPECT_EQ(derive(grammar("axiom: Leaf\nLeaf -> Leaf Leaf\nmodule: Leaf")).size(), 2u);
}

TEST(Parser, StatementsContinueInsideParenthesesAndAfterCommas) {
  const Grammar g = grammar(
      "define a = 1\n"
      "axiom: A(a,\n"
      "         2)\n"
      "A(x, y) -> B(x + y,   # a comment inside\n"
      "             x - y)\n"
      "surface s: polygon (0, 0), (1, 0),\n"
      "  (0, 1)\n");
  EXPECT_EQ(g.productions.productions.size(), 1u);
  EXPECT_EQ(g.productions.productions[0].text, "A(x, y) -> B(x + y, x - y)");
  EXPECT_EQ(to_string(g.symbols, derive(g)), "B(3,-1)");
  ASSERT_EQ(g.surfaces.size(), 1u);
  EXPECT_EQ(g.surfaces[0].points.size(), 3u);
}

TEST(Parser, DefinesAndOverrides) {
  const std::string text = "define n = 2\ndefine m = n * 3 + 1\nderivation length: n\naxiom: A(m)\nA(x) -> A(x + n)";
  EXPECT_EQ(derived(text), "A(11)");
  ParseOptions o;
  o.defines["n"] = 1;
  const Grammar g = grammar(text, o);
  EXPECT_EQ(g.derivation_length, 1);
  EXPECT_EQ(to_string(g.symbols, derive(g)), "A(5)");  // m = 1 * 3 + 1, one step
}

TEST(Parser, ArrowsConditionsAndProbabilities) {
  const Grammar g = grammar(
      "axiom: A(1)\n"
      "A(x) : * --> B\n"
      "B : 1 > 0 -> C : 0.25\n"
      "- -> +\n");
  ASSERT_EQ(g.productions.productions.size(), 3u);
  EXPECT_FALSE(g.productions.productions[0].condition);
  EXPECT_TRUE(g.productions.productions[1].condition);
  ASSERT_TRUE(g.productions.productions[1].probability);
  EXPECT_EQ(g.productions.productions[1].probability->constant_value(), 0.25);
  EXPECT_EQ(g.symbols.name(g.productions.productions[2].predecessor.symbol), "-");
}

TEST(Parser, ContextsAndSlots) {
  const Grammar g = grammar("axiom: A\nignore: + -\nA(a) B(b) < C(c) > [ D(d) ] E(e) : a < e -> X(a, b, c, d, e)");
  const Production& p = g.productions.productions[0];
  EXPECT_EQ(p.left.size(), 2u);
  EXPECT_EQ(p.right.size(), 4u);
  EXPECT_EQ(p.slot_names, (std::vector<std::string>{"a", "b", "c", "d", "e"}));
  EXPECT_EQ(p.predecessor.first_slot, 2);
  EXPECT_TRUE(g.productions.context_sensitive);
  EXPECT_TRUE(g.ignored[std::size_t(g.symbols.find("+"))]);
  EXPECT_FALSE(g.ignored[std::size_t(g.symbols.find("A"))]);
  const Grammar c = grammar("axiom: A\nconsider: A B");
  EXPECT_FALSE(c.ignored[std::size_t(c.symbols.find("A"))]);
  EXPECT_TRUE(c.ignored[std::size_t(c.symbols.find("F"))]);
  EXPECT_FALSE(c.ignored[SymbolTable::push_id]);
}

TEST(Parser, SyntaxErrorsNameLineColumnFoundAndExpected) {
  EXPECT_EQ(parse_error("axiom: A\nA B -> C"), "t.lsys:2:3: found 'B', expected '<', '>', ':' or '->' (a production rewrites one module)");
  EXPECT_EQ(parse_error("axiom: A\nA(x -> B"), "t.lsys:2:5: found '->', expected ',' or ')'");
  EXPECT_EQ(parse_error("axiom: A\nA(1) -> B"), "t.lsys:2:3: found '1', expected a parameter name");
  EXPECT_EQ(parse_error("axiom: A\nA(x) : x > -> B"), "t.lsys:2:12: found '->', expected an expression");
  EXPECT_EQ(parse_error("axiom: A\nA : x"), "t.lsys:2:5: undefined parameter 'x' in production 'A : x'; no parameters are defined here");
  EXPECT_EQ(parse_error("axiom: A\nA(x) : x > 1 B"), "t.lsys:2:14: found 'B', expected '->'");
  EXPECT_EQ(parse_error("axiom: A\nA > B C"), "t.lsys:2:8: found end of file, expected ':' or '->'");
  EXPECT_EQ(parse_error("axiom: A\nA\n"), "t.lsys:2:2: found end of line, expected '>', ':' or '->'");
  EXPECT_EQ(parse_error("axiom: A\nA -> B )"), "t.lsys:2:8: found ')', expected a module, ':' or end of line");
  EXPECT_EQ(parse_error("axiom: A\nA -> B : 0.5 C"), "t.lsys:2:14: found 'C', expected an operator or end of line");
  EXPECT_EQ(parse_error("axiom: A ? B"), "t.lsys:1:10: found '?', expected a module");
  EXPECT_EQ(parse_error("axiom: A\nA -> ~ (1)"), "t.lsys:2:8: found '(', expected a surface name after '~'");
  EXPECT_EQ(parse_error("axiom: A\nB C < A D -> E"), "t.lsys:2:9: found 'D', expected '>', ':' or '->' (a production rewrites one module)");
  EXPECT_EQ(parse_error("axiom: A\n[ A < B -> C"), "t.lsys:2:1: found '[', expected a module: brackets are only allowed in a right context");
  EXPECT_EQ(parse_error("axiom: A\n] -> C"), "t.lsys:2:1: found ']', expected a module: brackets are only allowed in a right context");
  EXPECT_EQ(parse_error("axiom: A\nA -> B(1,)"), "t.lsys:2:10: found ')', expected an expression");
  EXPECT_EQ(parse_error("axiom: F\nsides: 4 4"), "t.lsys:2:10: found '4', expected end of line");
  EXPECT_EQ(parse_error("define = 3\naxiom: A"), "t.lsys:1:8: found '=', expected a constant name after 'define'");
  EXPECT_EQ(parse_error("axiom: A(1\n"), "t.lsys:1:11: found end of file, expected ',' or ')'");
  EXPECT_EQ(parse_error("surface s: spline (0, 0)\naxiom: A"), "t.lsys:1:12: found 'spline', expected 'polygon' or 'curve'");
  EXPECT_EQ(parse_error("tropism: 0, 0\naxiom: A"), "t.lsys:1:14: found end of line, expected ',' (tropism: x, y, z, elasticity)");
}

TEST(Parser, UnknownStatementsAreErrors) {
  EXPECT_EQ(parse_error("axiom: A\nderivaton length: 3"),
            "t.lsys:2:1: unknown statement 'derivaton length:'; expected a production or one of axiom:, derivation "
            "length:, ignore:, consider:, module:, angle:, length:, diameter:, sides:, tropism:, productions:, "
            "homomorphism:, decomposition:, maximum depth:, surface NAME:, define NAME = value");
  EXPECT_EQ(parse_error("axiom: A\nLeaf : 1 -> B"),
            "t.lsys:2:1: unknown statement 'Leaf:'; expected a production or one of axiom:, derivation length:, "
            "ignore:, consider:, module:, angle:, length:, diameter:, sides:, tropism:, productions:, homomorphism:, "
            "decomposition:, maximum depth:, surface NAME:, define NAME = value (a module name of several letters is "
            "declared first: 'module: Leaf')");
}

TEST(Parser, SemanticErrors) {
  EXPECT_EQ(parse_error("derivation length: 2"), "t.lsys: the grammar has no 'axiom:'");
  EXPECT_EQ(parse_error("axiom: A\naxiom: B"), "t.lsys:2:1: 'axiom' is given twice (first on line 1)");
  EXPECT_EQ(parse_error("axiom: A\nderivation length: 2.5"),
            "t.lsys:2:20: the derivation length is 2.5, expected a whole number from 0 to 1000000");
  EXPECT_EQ(parse_error("axiom: A\nsides: 2"), "t.lsys:2:8: the number of sides is 2, expected a whole number from 3 to 64");
  EXPECT_EQ(parse_error("axiom: A\ndiameter: -1"), "t.lsys:2:11: the diameter is -1 m, expected 0 or more");
  EXPECT_EQ(parse_error("axiom: A\nangle: 1/0"), "t.lsys:2:8: division by zero in the angle");
  EXPECT_EQ(parse_error("axiom: A\nangle: sqrt(-1)"), "t.lsys:2:8: the angle is not a finite number");
  EXPECT_EQ(parse_error("axiom: A\ntropism: 0, 0, 0, 0.2"), "t.lsys:2:1: the tropism vector is zero");
  EXPECT_EQ(parse_error("axiom: A\nignore: [ F"), "t.lsys:2:9: brackets cannot be listed in 'ignore:'");
  EXPECT_EQ(parse_error("axiom: A\nignore: F(1)"), "t.lsys:2:10: found '(', expected a module name without parameters");
  EXPECT_EQ(parse_error("axiom: A\nignore: F\nconsider: A"), "t.lsys:3:1: 'ignore:' and 'consider:' cannot both be given");
  EXPECT_EQ(parse_error("axiom: A\nmaximum depth: 3"),
            "t.lsys:2:1: 'maximum depth:' belongs in a 'homomorphism:' or 'decomposition:' section");
  EXPECT_EQ(parse_error("axiom: A\nhomomorphism:\nmaximum depth: 0"),
            "t.lsys:3:16: the maximum depth is 0, expected a whole number from 1 to 10000");
  EXPECT_EQ(parse_error("axiom: A\nproductions: A"), "t.lsys:2:14: found 'A', expected end of line after a section name");
  EXPECT_EQ(parse_error("define n = 1\ndefine n = 2\naxiom: A"), "t.lsys:2:8: constant 'n' is defined twice (first on line 1)");
  EXPECT_EQ(parse_error("define n = uniform()\naxiom: A"),
            "t.lsys:1:12: random draw 'uniform' is not allowed in define 'n = uniform()' (it is evaluated once, "
            "without a seed)");
  ParseOptions o;
  o.defines["q"] = 2;
  EXPECT_EQ(parse_error("axiom: A", o), "t.lsys: no 'define q = ...' to override (given q = 2)");
  EXPECT_EQ(parse_error("module: axiom\naxiom: A"), "t.lsys:1:9: 'axiom' is a keyword and cannot name a module");
  EXPECT_EQ(parse_error("axiom: A\nA(x, x) -> B"), "t.lsys:2:6: parameter 'x' is named twice in production 'A(x, x) -> B'");
  EXPECT_EQ(parse_error("axiom: A\nA -> B : -0.5"), "t.lsys:2:10: probability -0.5 is negative in production 'A -> B : -0.5'");
  EXPECT_EQ(parse_error("axiom: A\nA(x) -> B(x * y)"),
            "t.lsys:2:15: undefined parameter 'y' in production 'A(x) -> B(x * y)'; the parameters are x");
}

TEST(Parser, TurtleCommandParametersAreChecked) {
  EXPECT_EQ(parse_error("axiom: F(1, 2, 3)"), "t.lsys:1:8: 'F' takes at most 2 parameters (length in m, end diameter in m), found 3");
  EXPECT_EQ(parse_error("axiom: A\nA -> f(1, 2)"), "t.lsys:2:6: 'f' takes at most 1 parameter (length in m), found 2");
  EXPECT_EQ(parse_error("axiom: +(1, 2)"), "t.lsys:1:8: '+' takes at most 1 parameter (angle in degrees), found 2");
  EXPECT_EQ(parse_error("axiom: !"), "t.lsys:1:8: '!' takes 1 parameter (diameter in m), found 0");
  EXPECT_EQ(parse_error("axiom: [(1)]"), "t.lsys:1:8: '[' takes no parameters, found 1");
  EXPECT_EQ(parse_error("axiom: $(1)"), "t.lsys:1:8: '$' takes no parameters, found 1");
  EXPECT_EQ(parse_error("axiom: @bark(1)"), "t.lsys:1:8: '@bark' takes no parameters, found 1");
}

TEST(Parser, SurfacesAreDefinedOrBuiltIn) {
  const Grammar g = grammar(
      "surface kite: polygon (0, 0) (0.3, 0.4) (0, 1) (-0.3, 0.4)\n"
      "surface strap: curve 4 (0, 0.02), (0.5, 0.03, 0.05), (1, 0, 0.2)\n"
      "axiom: ~kite ~strap(2) ~broadleaf(0.1, 0.08) ~blade(0.3, 0.01, 45) ~disc");
  ASSERT_EQ(g.surfaces.size(), 5u);
  EXPECT_EQ(g.surfaces[0].name, "kite");
  EXPECT_NEAR(g.surfaces[0].area, 0.3, 1e-12);
  EXPECT_EQ(g.surfaces[1].kind, Surface::Kind::mesh);
  EXPECT_EQ(g.surfaces[2].name, "broadleaf");
  EXPECT_EQ(g.surface_of[std::size_t(g.symbols.find("~disc"))], 4);
  EXPECT_EQ(parse_error("axiom: ~maple(1)"),
            "t.lsys:1:8: unknown surface 'maple'; define it with 'surface maple: polygon ...' or use a built-in surface "
            "(broadleaf, blade, disc)");
  EXPECT_EQ(parse_error("axiom: ~disc(1, 2, 3)"), "t.lsys:1:8: '~disc' takes at most 2 parameters (length, width), found 3");
  EXPECT_EQ(parse_error("axiom: ~blade(1, 2, 3, 4)"),
            "t.lsys:1:8: '~blade' takes at most 3 parameters (length, width, bend in degrees), found 4");
  EXPECT_EQ(parse_error("surface disc: polygon (0, 0) (1, 0) (0, 1)\naxiom: A"),
            "t.lsys:1:1: 'disc' is a built-in surface and cannot be redefined");
  EXPECT_EQ(parse_error("surface s: polygon (0, 0) (1, 0)\naxiom: A"),
            "t.lsys:1:1: surface 's' has 2 points: a polygon needs at least 3");
  EXPECT_EQ(parse_error("surface s: polygon (0, 0) (1, 0) (2, 0)\naxiom: A"), "t.lsys:1:1: surface 's' has no area");
  EXPECT_EQ(parse_error("surface s: curve (0, 0.1)\naxiom: A"), "t.lsys:1:1: surface 's' has 1 stations: a curve needs at least 2");
  EXPECT_EQ(parse_error("surface s: polygon (0, 0) (1, 0) (0, 1)\nsurface s: polygon (0, 0) (1, 0) (0, 1)\naxiom: A"),
            "t.lsys:2:1: surface 's' is defined twice");
  EXPECT_EQ(parse_error("surface s: polygon (0, 0, 0, 0)\naxiom: A"), "t.lsys:1:28: found ',', expected ',' or ')'");
}

TEST(Parser, MoreErrorPaths) {
  EXPECT_EQ(parse_error("module: 3\naxiom: A"), "t.lsys:1:9: found '3', expected a module name");
  EXPECT_EQ(parse_error("module: Ab Cd\naxiom: A"), "t.lsys:1:12: found 'Cd', expected ',' or end of line");
  EXPECT_EQ(parse_error("define n 3\naxiom: A"), "t.lsys:1:10: found '3', expected '=' after the constant name");
  EXPECT_EQ(parse_error("define n = 3 4\naxiom: A"), "t.lsys:1:14: found '4', expected an operator or end of line");
  EXPECT_EQ(parse_error("axiom: @ 1"), "t.lsys:1:10: found '1', expected a component name after '@'");
  EXPECT_EQ(parse_error("axiom: A\n)"), "t.lsys:2:1: found ')', expected a statement or a production");
  EXPECT_EQ(parse_error("axiom: A\nA < -> B"), "t.lsys:2:5: found '->', expected a predecessor module after '<'");
  EXPECT_EQ(parse_error("axiom: A\nA > -> B"), "t.lsys:2:5: found '->', expected a right context after '>'");
  EXPECT_EQ(parse_error("surface a b: polygon (0, 0) (1, 0) (0, 1)\naxiom: A"),
            "t.lsys:1:1: 'a b' is not a surface name (letters, digits and _)");
  EXPECT_EQ(parse_error("surface s: polygon 0, 0\naxiom: A"),
            "t.lsys:1:20: found '0', expected '(' starting a point (x, y) or (x, y, z)");
  EXPECT_EQ(parse_error("surface s: curve 99 (0, 1) (1, 0)\naxiom: A"),
            "t.lsys:1:18: the number of subdivisions is 99, expected a whole number from 1 to 64");
  EXPECT_EQ(parse_error("axiom: A(1e999)"), "t.lsys:1:10: '1e999' is not a number");
  std::string many = "axiom: A(0";
  for (int i = 0; i < 255; ++i) many += ",0";
  EXPECT_EQ(parse_error(many + ")"), "t.lsys:1:8: module 'A' has 256 parameters, at most 255 are allowed");
  std::string names = "axiom:";
  for (int i = 0; i < 70000; ++i) names += fmt::format(" @c{}", i);
  EXPECT_EQ(parse_error(names), "too many distinct module names (at most 65535)");
  EXPECT_EQ(error_of([] { derive(grammar("axiom: A(sqrt(-1))")); }), "t.lsys: a value that is not finite in the axiom (module A)");
}

TEST(Parser, ByteOrderMarkAndWindowsLineEnds) {
  EXPECT_EQ(derived("\xEF\xBB\xBF" "derivation length: 1\r\naxiom: A\r\nA -> B C\r\n"), "BC");
}

TEST(Parser, FilesThatCannotBeRead) {
  EXPECT_EQ(error_of([] { load_grammar("/nonexistent/plant.lsys"); }),
            "cannot open '/nonexistent/plant.lsys': No such file or directory");
  EXPECT_EQ(error_of([] { load_grammar("/dev/zero"); }), "cannot read '/dev/zero': not a regular file");
}

TEST(Parser, ExampleGrammarsParse) {
  for (const char* name : {"koch", "tree", "tuft"}) {
    const Grammar g = load_grammar(std::string(SYLVA_SOURCE_DIR) + "/data/grammars/" + name + ".lsys");
    EXPECT_FALSE(g.axiom.empty()) << name;
  }
}
