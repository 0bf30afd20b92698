#include <sylva/lsystem/parser.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include <sylva/core/resources.hpp>
#include <sylva/lsystem/scanner.hpp>

namespace sylva::lsystem {
namespace {

constexpr const char* turtle_chars = "+-&^\\/|[]!$%{}.";

constexpr const char* keywords[] = {
    "axiom",  "derivation length", "ignore", "consider",    "module",        "modules",
    "angle",  "length",            "diameter", "sides",     "tropism",       "productions",
    "production", "homomorphism",  "interpretation", "decomposition", "maximum depth",
};

bool is_keyword(std::string_view key) {
  return std::find(std::begin(keywords), std::end(keywords), key) != std::end(keywords);
}

std::string keyword_list() {
  std::string out;
  for (const char* k : keywords)
    if (std::strcmp(k, "modules") != 0 && std::strcmp(k, "production") != 0 && std::strcmp(k, "interpretation") != 0)
      out += fmt::format("{}:, ", k);
  return out + "surface NAME:, define NAME = value";
}

// What a turtle command accepts: at least `min`, at most `max` parameters, described by `what`.
struct Arity {
  int min = 0, max = 255;
  const char* what = "";
};

Arity turtle_arity(TurtleCommand c) {
  switch (c) {
    case TurtleCommand::draw: return {0, 2, "length in m, end diameter in m"};
    case TurtleCommand::move: return {0, 1, "length in m"};
    case TurtleCommand::turn_left:
    case TurtleCommand::turn_right:
    case TurtleCommand::pitch_down:
    case TurtleCommand::pitch_up:
    case TurtleCommand::roll_left:
    case TurtleCommand::roll_right: return {0, 1, "angle in degrees"};
    case TurtleCommand::set_diameter: return {1, 1, "diameter in m"};
    case TurtleCommand::none:
    case TurtleCommand::surface: return {0, 255, ""};
    default: return {0, 0, ""};
  }
}

std::string plural(std::size_t n, const char* word) { return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s"); }

class Parser {
 public:
  Parser(const SourceText& src, const ParseOptions& options) : m_src(src), m_options(options) {
    m_grammar.file = src.file();
  }

  Grammar run() {
    const std::vector<StatementRange> statements = split_statements(m_src);
    // Module declarations first: they decide how every module string splits into modules.
    for (const StatementRange& r : statements) {
      Cursor c(m_src, r);
      const std::string key = read_key(c);
      if (key == "module" || key == "modules") declare_modules(c);
    }
    std::sort(m_declared.begin(), m_declared.end(),
              [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
    for (const StatementRange& r : statements) statement(r);
    finish();
    return std::move(m_grammar);
  }

 private:
  // The `words:` a statement starts with ("derivation length", "surface leaf"), or "" if it does not
  // start with one. The cursor is left after the colon, or where it was.
  std::string read_key(Cursor& c) {
    c.skip_space();
    const std::size_t start = c.pos();
    std::size_t p = 0;
    while (is_name_char(c.peek_raw(p)) || c.peek_raw(p) == ' ' || c.peek_raw(p) == '\t') ++p;
    if (p == 0 || !is_name_start(c.peek_raw()) || c.peek_raw(p) != ':') return "";
    std::string key;
    std::istringstream words{std::string(c.text(start, start + p))};
    for (std::string w; words >> w;) key += (key.empty() ? "" : " ") + w;
    c.advance(p + 1);
    return key;
  }

  void declare_modules(Cursor& c) {
    do {
      const std::size_t at = (c.skip_space(), c.pos());
      const auto name = c.identifier();
      if (!name) c.fail_expected("a module name");
      if (is_keyword(*name) || *name == "define" || *name == "surface")
        c.fail_at(at, fmt::format("'{}' is a keyword and cannot name a module", *name));
      if (std::find(m_declared.begin(), m_declared.end(), *name) == m_declared.end()) m_declared.emplace_back(*name);
    } while (c.accept(','));
    if (!c.at_end()) c.fail_expected("',' or end of line");
  }

  std::string statement_text(StatementRange r) const {
    std::string out;
    const std::string_view t = m_src.text().substr(r.begin, r.end - r.begin);
    bool space = false;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] == '#') {
        while (i + 1 < t.size() && t[i + 1] != '\n') ++i;
        continue;
      }
      if (t[i] == ' ' || t[i] == '\t' || t[i] == '\n' || t[i] == '\r') {
        space = !out.empty();
        continue;
      }
      if (space) out += ' ';
      space = false;
      out += t[i];
    }
    return out;
  }

  void once(const std::string& key, Cursor& c, std::size_t at) {
    const int line = m_src.location(at).line;
    const auto [it, fresh] = m_seen.emplace(key, line);
    if (!fresh) c.fail_at(at, fmt::format("'{}' is given twice (first on line {})", key, it->second));
  }

  void statement(StatementRange r) {
    Cursor c(m_src, r);
    c.skip_space();
    const std::size_t at = c.pos();
    if (c.accept_word("define")) return define(c, r);
    const std::string key = read_key(c);
    if (key.empty()) return production(c, r);
    if (key == "module" || key == "modules") return;  // read before
    if (key.starts_with("surface ")) return surface(c, key.substr(8), at);
    if (key == "productions" || key == "production" || key == "homomorphism" || key == "interpretation" ||
        key == "decomposition") {
      m_section = key == "homomorphism" || key == "interpretation" ? &m_grammar.homomorphism
                  : key == "decomposition"                         ? &m_grammar.decomposition
                                                                   : &m_grammar.productions;
      m_section_name = key == "interpretation" ? "homomorphism" : key == "production" ? "productions" : key;
      if (!c.at_end()) c.fail_expected("end of line after a section name");
      return;
    }
    if (is_keyword(key)) {
      once(key == "maximum depth" ? key + " of " + m_section_name : key, c, at);
      setting(c, key, at);
      if (!c.at_end()) c.fail_expected("end of line");
      return;
    }
    // A single module name before ':' is a production with a condition: "A : x > 1 -> B".
    if (key.size() == 1 || std::find(m_declared.begin(), m_declared.end(), key) != m_declared.end()) {
      c.set_pos(at);
      return production(c, r);
    }
    const bool one_word = key.find(' ') == std::string::npos;
    c.fail_at(at, fmt::format("unknown statement '{}:'; expected a production or one of {}{}", key, keyword_list(),
                              one_word ? fmt::format(" (a module name of several letters is declared first: "
                                                     "'module: {}')", key)
                                       : ""));
  }

  ExprScope constant_scope(std::string context) const {
    ExprScope s;
    s.constants = &m_grammar.constants;
    s.allow_random = false;
    s.context = std::move(context);
    return s;
  }

  double constant(Cursor& c, const std::string& what) {
    c.skip_space();
    const std::size_t at = c.pos();
    const Expr e = parse_expression(c, constant_scope(what));
    Rng unused;
    double v = 0;
    switch (e.eval(nullptr, unused, v)) {
      case EvalStatus::ok: return v;
      case EvalStatus::division_by_zero: c.fail_at(at, fmt::format("division by zero in {}", what));
      case EvalStatus::not_finite: c.fail_at(at, fmt::format("{} is not a finite number", what));
    }
    return v;
  }

  int whole(Cursor& c, const std::string& what, int lo, int hi) {
    c.skip_space();
    const std::size_t at = c.pos();
    const double v = constant(c, what);
    if (v != std::floor(v) || v < lo || v > hi)
      c.fail_at(at, fmt::format("{} is {}, expected a whole number from {} to {}", what, v, lo, hi));
    return int(v);
  }

  void define(Cursor& c, StatementRange r) {
    const std::size_t at = (c.skip_space(), c.pos());
    const auto name = c.identifier();
    if (!name) c.fail_expected("a constant name after 'define'");
    const std::string n(*name);
    c.expect('=', "'=' after the constant name");
    const double v = constant(c, fmt::format("define '{}'", statement_text(r).substr(7)));
    if (!c.at_end()) c.fail_expected("an operator or end of line");
    if (const auto it = m_define_lines.find(n); it != m_define_lines.end())
      c.fail_at(at, fmt::format("constant '{}' is defined twice (first on line {})", n, it->second));
    m_define_lines.emplace(n, m_src.location(at).line);
    const auto o = m_options.defines.find(n);
    m_grammar.constants[n] = o != m_options.defines.end() ? o->second : v;
  }

  void setting(Cursor& c, const std::string& key, std::size_t at) {
    Grammar& g = m_grammar;
    if (key == "axiom") {
      ExprScope s = constant_scope("the axiom");
      s.allow_random = true;
      g.axiom = successor(c, s);
      if (!c.at_end()) c.fail_expected("a module");
    } else if (key == "derivation length") {
      g.derivation_length = whole(c, "the derivation length", 0, 1'000'000);
    } else if (key == "ignore" || key == "consider") {
      if (m_seen.count(key == "ignore" ? "consider" : "ignore"))
        c.fail_at(at, "'ignore:' and 'consider:' cannot both be given");
      m_consider = key == "consider";
      while (!c.at_end()) {
        SymbolId id = 0;
        std::size_t mat = 0;
        if (!symbol(c, id, mat)) c.fail_expected("a module name");
        if (g.symbols.is_bracket(id)) c.fail_at(mat, fmt::format("brackets cannot be listed in '{}:'", key));
        if (c.peek() == '(') c.fail_expected("a module name without parameters");
        m_context_set.push_back(id);
      }
    } else if (key == "angle") {
      g.turtle.angle_deg = constant(c, "the angle");
    } else if (key == "length") {
      g.turtle.length = constant(c, "the length");
    } else if (key == "diameter") {
      const std::size_t vat = (c.skip_space(), c.pos());
      g.turtle.diameter = constant(c, "the diameter");
      if (g.turtle.diameter < 0) c.fail_at(vat, fmt::format("the diameter is {} m, expected 0 or more", g.turtle.diameter));
    } else if (key == "sides") {
      g.turtle.sides = whole(c, "the number of sides", 3, 64);
    } else if (key == "tropism") {
      Vec3 t;
      t.x = constant(c, "tropism x");
      c.expect(',', "',' (tropism: x, y, z, elasticity)");
      t.y = constant(c, "tropism y");
      c.expect(',', "',' (tropism: x, y, z, elasticity)");
      t.z = constant(c, "tropism z");
      c.expect(',', "',' (tropism: x, y, z, elasticity)");
      g.turtle.elasticity = constant(c, "the tropism elasticity");
      if (length(t) == 0 && g.turtle.elasticity != 0) c.fail_at(at, "the tropism vector is zero");
      if (length(t) > 0) g.turtle.tropism = normalize(t);
    } else if (key == "maximum depth") {
      if (m_section == &g.productions)
        c.fail_at(at, "'maximum depth:' belongs in a 'homomorphism:' or 'decomposition:' section");
      m_section->max_depth = whole(c, "the maximum depth", 1, 10'000);
    }
  }

  // One module symbol at the cursor, or false if none starts there.
  bool symbol(Cursor& c, SymbolId& id, std::size_t& at) {
    c.skip_space();
    at = c.pos();
    const char ch = c.peek_raw();
    SymbolTable& t = m_grammar.symbols;
    if (ch == '~' || ch == '@') {
      c.advance();
      if (!is_name_start(c.peek_raw()))
        c.fail_expected(ch == '~' ? "a surface name after '~'" : "a component name after '@'");
      std::size_t n = 0;
      while (is_name_char(c.peek_raw(n))) ++n;
      id = t.intern(c.text(at, at + 1 + n));
      c.advance(n);
      if (ch == '~') m_surface_uses.push_back({id, at, 0});
      return true;
    }
    if ((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z')) {
      const std::string_view rest = c.text(at, c.end());
      for (const std::string& name : m_declared) {
        if (rest.starts_with(name)) {
          id = t.intern(name);
          c.advance(name.size());
          return true;
        }
      }
      id = t.intern(std::string(1, ch));
      c.advance();
      return true;
    }
    if (ch != '\0' && std::strchr(turtle_chars, ch) && c.arrow_length() == 0) {
      id = t.intern(std::string(1, ch));
      c.advance();
      return true;
    }
    return false;
  }

  std::vector<SuccessorModule> successor(Cursor& c, const ExprScope& scope) {
    std::vector<SuccessorModule> out;
    SymbolId id = 0;
    std::size_t at = 0;
    while (symbol(c, id, at)) {
      SuccessorModule m;
      m.symbol = id;
      if (c.accept('(')) {
        do m.params.push_back(parse_expression(c, scope));
        while (c.accept(','));
        c.expect(')', "',' or ')'");
      }
      const std::size_t n = m.params.size();
      if (n > 255) c.fail_at(at, fmt::format("module '{}' has {} parameters, at most 255 are allowed", m_grammar.symbols.name(id), n));
      const TurtleCommand cmd = m_grammar.symbols.command(id);
      const Arity a = turtle_arity(cmd);
      if (int(n) < a.min || int(n) > a.max) {
        const std::string name = m_grammar.symbols.name(id);
        if (a.max == 0) c.fail_at(at, fmt::format("'{}' takes no parameters, found {}", name, n));
        c.fail_at(at, fmt::format("'{}' takes {}{} ({}), found {}", name, a.min == a.max ? "" : "at most ",
                                  plural(std::size_t(a.max), "parameter"), a.what, n));
      }
      if (cmd == TurtleCommand::surface) m_surface_uses.back().params = n;
      if (cmd == TurtleCommand::cut && m_section != &m_grammar.homomorphism) m_grammar.uses_cut = true;
      out.push_back(std::move(m));
    }
    return out;
  }

  // Pattern modules with their formal parameters; `starts` receives where each begins.
  void pattern(Cursor& c, Production& p, std::vector<PatternModule>& out, bool right_context,
               std::vector<std::size_t>* starts = nullptr) {
    SymbolId id = 0;
    std::size_t at = 0;
    while (symbol(c, id, at)) {
      const bool bracket = m_grammar.symbols.is_bracket(id);
      if (bracket && !right_context)
        c.fail_at(at, fmt::format("found '{}', expected a module: brackets are only allowed in a right context",
                                  m_grammar.symbols.name(id)));
      if (starts) starts->push_back(at);
      PatternModule m;
      m.symbol = id;
      m.first_slot = std::uint16_t(p.slot_names.size());
      if (!bracket && c.accept('(')) {
        do {
          const std::size_t nat = (c.skip_space(), c.pos());
          const auto name = c.identifier();
          if (!name) c.fail_expected("a parameter name");
          if (std::find(p.slot_names.begin(), p.slot_names.end(), *name) != p.slot_names.end())
            c.fail_at(nat, fmt::format("parameter '{}' is named twice in production '{}'", *name, p.text));
          p.slot_names.emplace_back(*name);
          ++m.arity;
        } while (c.accept(','));
        c.expect(')', "',' or ')'");
        if (p.slot_names.size() > 255) c.fail_at(at, "a production names more than 255 parameters");
      }
      out.push_back(m);
    }
  }

  void production(Cursor& c, StatementRange r) {
    Production p;
    p.text = statement_text(r);
    c.skip_space();
    p.where = m_src.location(c.pos());
    p.where.column = 0;
    // Formal parameters take slots in reading order: left context, predecessor, right context.
    std::vector<PatternModule> first;
    std::vector<std::size_t> starts;
    pattern(c, p, first, false, &starts);
    if (first.empty()) c.fail_expected("a statement or a production");
    if (c.peek() == '<') {
      c.advance();
      p.left = std::move(first);
      std::vector<PatternModule> pred;
      starts.clear();
      pattern(c, p, pred, false, &starts);
      if (pred.empty()) c.fail_expected("a predecessor module after '<'");
      if (pred.size() > 1) {
        c.set_pos(starts[1]);
        c.fail_expected("'>', ':' or '->' (a production rewrites one module)");
      }
      p.predecessor = pred[0];
    } else {
      if (first.size() > 1) {
        c.set_pos(starts[1]);
        c.fail_expected("'<', '>', ':' or '->' (a production rewrites one module)");
      }
      p.predecessor = first[0];
    }
    if (c.peek() == '>') {
      c.advance();
      pattern(c, p, p.right, true);
      if (p.right.empty()) c.fail_expected("a right context after '>'");
    }
    ExprScope scope;
    scope.params = p.slot_names;
    scope.constants = &m_grammar.constants;
    scope.context = fmt::format("production '{}'", p.text);
    if (c.accept(':')) {
      if (!c.accept('*')) p.condition = parse_expression(c, scope);
    }
    const std::size_t arrow = c.arrow_length();
    if (arrow == 0) {
      if (p.condition) c.fail_expected("'->'");
      if (!p.right.empty()) c.fail_expected("':' or '->'");
      c.fail_expected("'>', ':' or '->'");
    }
    c.advance(arrow);
    p.successor = successor(c, scope);
    if (c.accept(':')) {
      const std::size_t pat = (c.skip_space(), c.pos());
      p.probability = parse_expression(c, scope);
      if (p.probability->is_constant() && p.probability->constant_value() < 0)
        c.fail_at(pat, fmt::format("probability {} is negative in production '{}'", p.probability->constant_value(), p.text));
      if (!c.at_end()) c.fail_expected("an operator or end of line");
    } else if (!c.at_end()) {
      c.fail_expected("a module, ':' or end of line");
    }
    m_section->productions.push_back(std::move(p));
  }

  void surface(Cursor& c, const std::string& name, std::size_t at) {
    if (name.empty() || !is_name_start(name[0]) ||
        !std::all_of(name.begin(), name.end(), [](char ch) { return is_name_char(ch); }))
      c.fail_at(at, fmt::format("'{}' is not a surface name (letters, digits and _)", name));
    if (is_builtin_surface(name)) c.fail_at(at, fmt::format("'{}' is a built-in surface and cannot be redefined", name));
    for (const Surface& s : m_grammar.surfaces)
      if (s.name == name) c.fail_at(at, fmt::format("surface '{}' is defined twice", name));
    const std::string what = fmt::format("a point of surface '{}'", name);
    try {
      if (c.accept_word("polygon")) {
        std::vector<Vec3> pts;
        while (!c.at_end()) {
          c.expect('(', "'(' starting a point (x, y) or (x, y, z)");
          Vec3 p;
          p.x = constant(c, what);
          c.expect(',', "','");
          p.y = constant(c, what);
          if (c.accept(',')) p.z = constant(c, what);
          c.expect(')', "',' or ')'");
          pts.push_back(p);
          c.accept(',');
        }
        m_grammar.surfaces.push_back(polygon_surface(name, std::move(pts)));
      } else if (c.accept_word("curve")) {
        int sub = 1;
        if (c.peek() != '(' && !c.at_end()) sub = whole(c, "the number of subdivisions", 1, 64);
        std::vector<CurveStation> st;
        while (!c.at_end()) {
          c.expect('(', "'(' starting a station (y, half width) or (y, half width, z)");
          CurveStation s;
          s.y = constant(c, what);
          c.expect(',', "','");
          s.half_width = constant(c, what);
          if (c.accept(',')) s.z = constant(c, what);
          c.expect(')', "',' or ')'");
          st.push_back(s);
          c.accept(',');
        }
        m_grammar.surfaces.push_back(curve_surface(name, st, sub));
      } else {
        c.fail_expected("'polygon' or 'curve'");
      }
    } catch (const InputError& e) {
      if (e.where()) throw;
      c.fail_at(at, e.what());
    }
  }

  void finish() {
    Grammar& g = m_grammar;
    for (const auto& [name, value] : m_options.defines)
      if (!m_define_lines.count(name))
        throw InputError(fmt::format("{}: no 'define {} = ...' to override (given {} = {})", g.file, name, name, value));
    if (!m_seen.count("axiom")) throw InputError(SourceLocation{g.file, 0, 0}, "the grammar has no 'axiom:'");
    if (!m_seen.count("derivation length")) g.derivation_length = 1;

    g.surface_of.assign(g.symbols.size(), -1);
    for (const SurfaceUse& u : m_surface_uses) {
      const std::string_view name = g.symbols.payload(u.symbol);
      auto it = std::find_if(g.surfaces.begin(), g.surfaces.end(), [&](const Surface& s) { return s.name == name; });
      if (it == g.surfaces.end()) {
        if (!is_builtin_surface(name))
          throw InputError(m_src.location(u.at),
                           fmt::format("unknown surface '{}'; define it with 'surface {}: polygon ...' or use a "
                                       "built-in surface (broadleaf, blade, disc)",
                                       name, name));
        g.surfaces.push_back(builtin_surface(name));
        it = g.surfaces.end() - 1;
      }
      if (int(u.params) > it->max_params())
        throw InputError(m_src.location(u.at),
                         fmt::format("'~{}' takes at most {} parameters ({}), found {}", name, it->max_params(),
                                     it->max_params() == 3 ? "length, width, bend in degrees" : "length, width",
                                     u.params));
      g.surface_of[u.symbol] = std::int32_t(it - g.surfaces.begin());
    }

    g.ignored.assign(g.symbols.size(), m_consider ? 1 : 0);
    for (SymbolId id : m_context_set) g.ignored[id] = m_consider ? 0 : 1;
    g.ignored[SymbolTable::push_id] = g.ignored[SymbolTable::pop_id] = 0;
    for (RuleSet* rs : {&g.productions, &g.decomposition, &g.homomorphism}) rs->build_index(g.symbols.size());
  }

  struct SurfaceUse {
    SymbolId symbol;
    std::size_t at;
    std::size_t params;
  };

  const SourceText& m_src;
  const ParseOptions& m_options;
  Grammar m_grammar;
  std::vector<std::string> m_declared;  // longest first
  RuleSet* m_section = &m_grammar.productions;
  std::string m_section_name = "productions";
  std::map<std::string, int> m_seen;          // key -> line
  std::map<std::string, int> m_define_lines;  // constant -> line
  std::vector<SurfaceUse> m_surface_uses;
  std::vector<SymbolId> m_context_set;
  bool m_consider = false;
};

}  // namespace

void RuleSet::build_index(std::size_t symbol_count) {
  by_symbol.assign(symbol_count, {});
  context_sensitive = false;
  for (std::size_t i = 0; i < productions.size(); ++i) {
    by_symbol[productions[i].predecessor.symbol].push_back(std::uint32_t(i));
    context_sensitive = context_sensitive || productions[i].context_sensitive();
  }
}

Grammar parse_grammar(std::string_view text, const std::string& file, const ParseOptions& options) {
  std::string t(text);
  if (t.starts_with("\xEF\xBB\xBF")) t.replace(0, 3, "   ");  // a UTF-8 byte order mark
  const SourceText src{std::move(t), file};
  return Parser(src, options).run();
}

Grammar load_grammar(const std::filesystem::path& path, const ParseOptions& options) {
  // A regular file of a size that fits in memory (not /dev/zero, not a 2 GB file by mistake).
  return parse_grammar(read_text_file(path, 4.0), path.string(), options);
}

}  // namespace sylva::lsystem
