#include "escapade/io/polynomial_json.hpp"

#include "escapade/io/text.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>
#include <stdexcept>

namespace escapade {

namespace {

// A term while parsing: PolynomialTerm with the power of the symbol t, which only a forcing
// factor's argument (h Omega t) may hold.
struct Term {
  PolynomialTerm t;
  int t_power = 0;
};
using Poly = std::vector<Term>;

bool same_monomial(const Term& a, const Term& b) {
  return a.t.parameter_powers == b.t.parameter_powers && a.t.state_powers == b.t.state_powers &&
         a.t.harmonic == b.t.harmonic && a.t_power == b.t_power;
}

// Like terms added, in the order they first appear; zero terms dropped.
Poly collect(const Poly& p) {
  Poly out;
  for (const Term& a : p) {
    bool merged = false;
    for (Term& b : out)
      if (same_monomial(a, b)) {
        b.t.number += a.t.number;
        merged = true;
        break;
      }
    if (!merged) out.push_back(a);
  }
  Poly nonzero;
  for (const Term& a : out)
    if (a.t.number != 0.0) nonzero.push_back(a);
  return nonzero;
}

class Parser {
 public:
  Parser(const std::string& text, const std::vector<std::string>& states, const std::vector<std::string>& parameters,
         int omega, std::string where)
      : s_(text), states_(states), parameters_(parameters), omega_(omega), where_(std::move(where)) {}

  Poly parse() {
    Poly p = sum();
    skip();
    if (i_ < s_.size()) fail("unexpected '" + quote_for_message(s_.substr(i_, 1)) + "'");
    return collect(p);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(where_ + ": " + what + " at character " + std::to_string(i_ + 1) + " of \"" +
                                quote_for_message(s_, 120) + "\"");
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  Term unit() const {
    Term t;
    t.t.parameter_powers.assign(parameters_.size(), 0);
    t.t.state_powers.assign(states_.size(), 0);
    return t;
  }
  Poly constant(double v) const {
    Term t = unit();
    t.t.number = v;
    return {t};
  }

  Poly sum() {
    Poly p = product();
    for (;;) {
      if (eat('+')) {
        const Poly q = product();
        p.insert(p.end(), q.begin(), q.end());
      } else if (eat('-')) {
        Poly q = product();
        for (Term& t : q) t.t.number = -t.t.number;
        p.insert(p.end(), q.begin(), q.end());
      } else {
        return p;
      }
    }
  }
  Poly product() {
    Poly p = unary();
    for (;;) {
      if (eat('*')) {
        p = multiply(p, unary());
      } else if (eat('/')) {
        p = multiply(p, inverse(unary()));
      } else {
        return p;
      }
    }
  }
  Poly unary() {
    if (eat('-')) {
      Poly p = unary();
      for (Term& t : p) t.t.number = -t.t.number;
      return p;
    }
    if (eat('+')) return unary();
    return power();
  }
  Poly power() {
    Poly base = atom();
    skip();
    bool is_power = false;
    if (i_ < s_.size() && s_[i_] == '^') {
      ++i_;
      is_power = true;
    } else if (i_ + 1 < s_.size() && s_[i_] == '*' && s_[i_ + 1] == '*') {
      i_ += 2;
      is_power = true;
    }
    if (!is_power) return base;
    skip();
    bool negative = false;
    if (eat('-')) negative = true;
    skip();
    const std::size_t start = i_;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
    if (start == i_ || (i_ < s_.size() && (s_[i_] == '.' || s_[i_] == 'e' || s_[i_] == 'E')))
      fail("a power is a whole number (x^3)");
    const int n = std::atoi(s_.substr(start, i_ - start).c_str());
    if (n > polynomial_max_degree) fail("a power above " + std::to_string(polynomial_max_degree));
    Poly out = constant(1.0);
    for (int k = 0; k < n; ++k) out = multiply(out, base);
    return negative ? inverse(out) : out;
  }
  Poly atom() {
    skip();
    if (i_ >= s_.size()) fail("an expression ends too soon");
    const char c = s_[i_];
    if (c == '(') {
      ++i_;
      Poly p = sum();
      if (!eat(')')) fail("a '(' without its ')'");
      return p;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* begin = s_.c_str() + i_;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin || !std::isfinite(v)) fail("a number that is not one");
      i_ += std::size_t(end - begin);
      return constant(v);
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = i_;
      while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) ++i_;
      const std::string name = s_.substr(start, i_ - start);
      if (name == "cos" || name == "sin") return harmonic(name == "cos");
      if (name == "pi") return constant(3.14159265358979323846);
      if (name == "t" || name == "theta") {
        Term t = unit();
        t.t_power = 1;
        if (name == "theta") t.t.parameter_powers[std::size_t(omega_)] = 1;
        return {t};
      }
      for (std::size_t k = 0; k < states_.size(); ++k)
        if (name == states_[k]) {
          Term t = unit();
          t.t.state_powers[k] = 1;
          return {t};
        }
      for (std::size_t k = 0; k < parameters_.size(); ++k)
        if (name == parameters_[k]) {
          Term t = unit();
          t.t.parameter_powers[k] = 1;
          return {t};
        }
      std::string known;
      for (const std::string& n : states_) known += (known.empty() ? "" : ", ") + n;
      std::string params;
      for (const std::string& n : parameters_) params += (params.empty() ? "" : ", ") + n;
      i_ = start;
      fail("'" + quote_for_message(name) + "' is neither a state (" + known + ") nor a parameter (" + params + ")");
    }
    fail("unexpected '" + quote_for_message(s_.substr(i_, 1)) + "'");
  }
  // cos(h theta) or sin(h theta), h = +-1 .. +-4 (theta = Omega t).
  Poly harmonic(bool is_cos) {
    if (!eat('(')) fail(std::string(is_cos ? "cos" : "sin") + " needs its argument in parentheses");
    const std::size_t at = i_;
    const Poly arg = collect(sum());
    if (!eat(')')) fail("a '(' without its ')'");
    const auto bad = [&] {
      i_ = at;
      fail("the forcing's argument is h*theta or h*Omega*t with h a whole number from 1 to " +
           std::to_string(polynomial_max_harmonics) + " (expand a phase: cos(theta + a) = cos(a) cos(theta) - sin(a) sin(theta))");
    };
    if (arg.size() != 1 || arg[0].t_power != 1 || arg[0].t.harmonic >= 0) bad();
    const Term& a = arg[0];
    for (std::size_t k = 0; k < parameters_.size(); ++k)
      if (a.t.parameter_powers[k] != (int(k) == omega_ ? 1 : 0)) bad();
    for (int e : a.t.state_powers)
      if (e != 0) bad();
    const double h = a.t.number;
    if (h != std::round(h) || h == 0.0 || std::fabs(h) > polynomial_max_harmonics) bad();
    Term t = unit();
    const int n = int(std::fabs(h));
    t.t.harmonic = 2 * (n - 1) + (is_cos ? 0 : 1);
    if (!is_cos && h < 0) t.t.number = -1.0;
    return {t};
  }
  Poly multiply(const Poly& a, const Poly& b) {
    Poly out;
    for (const Term& x : a)
      for (const Term& y : b) {
        Term t = x;
        t.t.number *= y.t.number;
        for (std::size_t k = 0; k < t.t.parameter_powers.size(); ++k) t.t.parameter_powers[k] += y.t.parameter_powers[k];
        int degree = 0;
        for (std::size_t k = 0; k < t.t.state_powers.size(); ++k) degree += (t.t.state_powers[k] += y.t.state_powers[k]);
        if (degree > polynomial_max_degree) fail("a term of degree above " + std::to_string(polynomial_max_degree));
        if (x.t.harmonic >= 0 && y.t.harmonic >= 0)
          fail("a product of two forcing factors: write it as a sum of harmonics (cos^2 = (1 + cos(2 theta)) / 2)");
        t.t.harmonic = std::max(x.t.harmonic, y.t.harmonic);
        t.t_power += y.t_power;
        out.push_back(t);
      }
    if (out.size() > 4096) fail("the expansion has too many terms");
    return out;
  }
  // 1 / p for one term of numbers and parameters: what a divisor may be.
  Poly inverse(const Poly& p) {
    const Poly c = collect(p);
    if (c.size() != 1) fail("only a product of numbers and parameters may divide (1/tau, not 1/(1 + x))");
    Term t = c[0];
    for (int e : t.t.state_powers)
      if (e != 0) fail("a state may not divide (the rates are polynomials in the state)");
    if (t.t.harmonic >= 0 || t.t_power != 0) fail("the forcing may not divide");
    t.t.number = 1.0 / t.t.number;
    for (int& e : t.t.parameter_powers) e = -e;
    return {t};
  }

  const std::string& s_;
  const std::vector<std::string>& states_;
  const std::vector<std::string>& parameters_;
  int omega_;
  std::string where_;
  std::size_t i_ = 0;
};

std::vector<PolynomialTerm> parse_rate(const std::string& text, const PolynomialSpec& spec, const std::string& where,
                                       bool noise) {
  const Poly p = Parser(text, spec.states, spec.parameters, spec.omega, where).parse();
  std::vector<PolynomialTerm> out;
  for (const Term& t : p) {
    if (t.t_power != 0 || t.t.parameter_powers[std::size_t(spec.omega)] != 0)
      throw std::invalid_argument(where + ": Omega and t appear only in the forcing's cos(h*Omega*t) or sin(h*theta)");
    if (noise) {
      if (t.t.harmonic >= 0) throw std::invalid_argument(where + ": the noise is additive and constant (no forcing in it)");
      for (int e : t.t.state_powers)
        if (e != 0) throw std::invalid_argument(where + ": the noise is additive and constant (no state in it)");
    }
    out.push_back(t.t);
  }
  return out;
}

bool identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::vector<std::string> names(const nlohmann::json& m, const char* key, const std::string& source, bool required) {
  if (!m.contains(key)) {
    if (required) throw std::invalid_argument(source + ": a polynomial model needs \"" + key + "\" (a list of names)");
    return {};
  }
  const nlohmann::json& a = m[key];
  if (!a.is_array()) throw std::invalid_argument(source + ": \"" + key + "\" is a list of names");
  std::vector<std::string> out;
  for (const nlohmann::json& n : a) {
    if (!n.is_string() || !identifier(n.get<std::string>()))
      throw std::invalid_argument(source + ": \"" + key + "\" holds names (letters, digits, _), not " +
                                  quote_for_message(n.dump()));
    out.push_back(n.get<std::string>());
  }
  return out;
}

// v for x, v1 .. for x1 .., else q_dot.
std::string default_velocity(const std::string& q) {
  if (q == "x") return "v";
  if (q.size() > 1 && q[0] == 'x' && std::isdigit(static_cast<unsigned char>(q[1]))) return "v" + q.substr(1);
  return q + "_dot";
}

}  // namespace

bool is_polynomial_model(const nlohmann::json& m) {
  return m.is_object() && m.contains("kind") && m["kind"].is_string() && m["kind"].get<std::string>() == "polynomial";
}

std::string polynomial_kind(const nlohmann::json& m, const std::string& source) {
  const std::size_t dof = names(m, "coordinates", source, true).size(), aux = names(m, "auxiliary", source, false).size();
  if (dof == 1 && aux == 0) return PolynomialKind<1, 0>::kind;
  if (dof == 2 && aux == 0) return PolynomialKind<2, 0>::kind;
  if (dof == 1 && aux == 1) return PolynomialKind<1, 1>::kind;
  throw std::invalid_argument(source + ": escapade runs polynomial models of 1 or 2 coordinates, or 1 with one auxiliary "
                              "state; this one has " + std::to_string(dof) + " and " + std::to_string(aux) +
                              " (register another shape in models/registry.hpp)");
}

std::shared_ptr<const PolynomialSpec> polynomial_spec(const nlohmann::json& m, const std::string& source) {
  if (!is_polynomial_model(m)) throw std::invalid_argument(source + ": not a polynomial model");
  for (auto it = m.begin(); it != m.end(); ++it) {
    static const std::set<std::string> keys{"kind", "coordinates", "velocities", "auxiliary", "parameters", "equations",
                                            "noise", "help", "response_range", "guesses"};
    if (!keys.count(it.key()))
      throw std::invalid_argument(source + ": '" + quote_for_message(it.key()) + "' is not a key of a polynomial model "
                                  "(coordinates, velocities, auxiliary, parameters, equations, noise, help, "
                                  "response_range, guesses)");
  }
  auto spec = std::make_shared<PolynomialSpec>();
  const std::vector<std::string> q = names(m, "coordinates", source, true);
  std::vector<std::string> v = names(m, "velocities", source, false);
  const std::vector<std::string> w = names(m, "auxiliary", source, false);
  if (q.empty()) throw std::invalid_argument(source + ": a polynomial model needs at least one coordinate");
  if (v.empty())
    for (const std::string& c : q) v.push_back(default_velocity(c));
  if (v.size() != q.size())
    throw std::invalid_argument(source + ": \"velocities\" names one velocity per coordinate (" + std::to_string(q.size()) + ")");
  spec->dof = int(q.size());
  spec->aux = int(w.size());
  spec->states = q;
  spec->states.insert(spec->states.end(), v.begin(), v.end());
  spec->states.insert(spec->states.end(), w.begin(), w.end());
  static const std::set<std::string> reserved{"cos", "sin", "t", "theta", "pi", "kind", "Omega"};
  std::set<std::string> seen;
  for (const std::string& n : spec->states) {
    if (reserved.count(n)) throw std::invalid_argument(source + ": '" + n + "' is reserved and cannot name a state");
    if (!seen.insert(n).second) throw std::invalid_argument(source + ": the state name '" + n + "' is used twice");
  }

  if (!m.contains("parameters") || !m["parameters"].is_object())
    throw std::invalid_argument(source + ": a polynomial model needs \"parameters\", an object of name: value (Omega among them)");
  for (auto it = m["parameters"].begin(); it != m["parameters"].end(); ++it) {
    const std::string n = it.key();
    if (!identifier(n)) throw std::invalid_argument(source + ": the parameter name '" + quote_for_message(n) + "' is not a name");
    if (n != "Omega" && reserved.count(n)) throw std::invalid_argument(source + ": '" + n + "' is reserved and cannot name a parameter");
    if (seen.count(n)) throw std::invalid_argument(source + ": '" + n + "' names both a state and a parameter");
    if (!it.value().is_number() || !std::isfinite(it.value().get<double>()))
      throw std::invalid_argument(source + ": the parameter " + quote_for_message(n) + " must be a finite number");
    spec->parameters.push_back(n);
    spec->defaults.push_back(it.value().get<double>());
  }
  if (int(spec->parameters.size()) > polynomial_max_parameters)
    throw std::invalid_argument(source + ": more than " + std::to_string(polynomial_max_parameters) + " parameters");
  spec->omega = -1;
  for (std::size_t i = 0; i < spec->parameters.size(); ++i)
    if (spec->parameters[i] == "Omega") spec->omega = int(i);
  if (spec->omega < 0) throw std::invalid_argument(source + ": the parameters need Omega (the forcing frequency)");
  const nlohmann::json help = m.value("help", nlohmann::json::object());
  if (!help.is_object()) throw std::invalid_argument(source + ": \"help\" is an object of parameter: text");
  for (auto it = help.begin(); it != help.end(); ++it)
    if (!m["parameters"].contains(it.key()) || !it.value().is_string())
      throw std::invalid_argument(source + ": \"help\" describes parameters, by name, as text ('" + quote_for_message(it.key()) + "')");
  for (const std::string& n : spec->parameters)
    spec->help.push_back(help.contains(n) ? help[n].get<std::string>() : n == "Omega" ? "forcing frequency" : "a coefficient");

  const int dim = 2 * spec->dof + spec->aux;
  if (!m.contains("equations") || !m["equations"].is_object())
    throw std::invalid_argument(source + ": a polynomial model needs \"equations\", an object of state: its rate (each velocity and "
                                "auxiliary state)");
  const nlohmann::json& eq = m["equations"];
  for (auto it = eq.begin(); it != eq.end(); ++it) {
    bool ok = false;
    for (int i = spec->dof; i < dim; ++i) ok = ok || spec->states[std::size_t(i)] == it.key();
    if (!ok) {
      const bool coordinate = std::find(q.begin(), q.end(), it.key()) != q.end();
      throw std::invalid_argument(source + ": \"equations\" has '" + quote_for_message(it.key()) + "', " +
                                  (coordinate ? "a coordinate (its rate is its velocity)" : "not a state") +
                                  ": it takes the rate of each velocity and auxiliary state");
    }
  }
  int terms = 0;
  for (int i = spec->dof; i < dim; ++i) {
    const std::string& n = spec->states[std::size_t(i)];
    if (!eq.contains(n)) throw std::invalid_argument(source + ": \"equations\" lacks the rate of " + n);
    if (!eq[n].is_string() && !eq[n].is_number())
      throw std::invalid_argument(source + ": the rate of " + n + " is a formula (text)");
    const std::string text = eq[n].is_string() ? eq[n].get<std::string>() : eq[n].dump();
    spec->rate_text.push_back(text);
    spec->rates.push_back(parse_rate(text, *spec, source + ": the rate of " + n, false));
    for (const PolynomialTerm& t : spec->rates.back()) {
      spec->harmonics = std::max(spec->harmonics, t.harmonic < 0 ? 0 : t.harmonic / 2 + 1);
      ++terms;
    }
  }
  if (terms > polynomial_max_terms)
    throw std::invalid_argument(source + ": " + std::to_string(terms) + " terms, more than " + std::to_string(polynomial_max_terms));

  const int rows = spec->dof + spec->aux;
  spec->noise_text.assign(std::size_t(rows), std::vector<std::string>(std::size_t(rows), ""));
  if (m.contains("noise")) {
    const nlohmann::json& g = m["noise"];
    if (!g.is_object()) throw std::invalid_argument(source + ": \"noise\" is an object of state: its noise (text, or a list of " +
                                                    std::to_string(rows) + ", one per noise column)");
    for (auto it = g.begin(); it != g.end(); ++it) {
      int r = -1;
      for (int i = spec->dof; i < dim; ++i)
        if (spec->states[std::size_t(i)] == it.key()) r = i - spec->dof;
      if (r < 0)
        throw std::invalid_argument(source + ": \"noise\" has '" + quote_for_message(it.key()) +
                                    "', which is not a velocity or auxiliary state (noise drives those only)");
      const auto text = [&](const nlohmann::json& e) {
        if (e.is_string()) return e.get<std::string>();
        if (e.is_number() && std::isfinite(e.get<double>())) return e.dump();
        throw std::invalid_argument(source + ": the noise of " + it.key() + " holds formulas or finite numbers");
      };
      if (it.value().is_array()) {
        if (int(it.value().size()) != rows)
          throw std::invalid_argument(source + ": the noise of " + it.key() + " is a list of " + std::to_string(rows) +
                                      " (one per noise column), not " + std::to_string(it.value().size()));
        for (int c = 0; c < rows; ++c) spec->noise_text[std::size_t(r)][std::size_t(c)] = text(it.value()[std::size_t(c)]);
      } else {
        spec->noise_text[std::size_t(r)][std::size_t(r)] = text(it.value());
      }
    }
  } else {
    for (int r = 0; r < spec->dof; ++r) spec->noise_text[std::size_t(r)][std::size_t(r)] = "1";
  }
  spec->noise.assign(std::size_t(rows), std::vector<std::vector<PolynomialTerm>>(std::size_t(rows)));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < rows; ++c) {
      const std::string& t = spec->noise_text[std::size_t(r)][std::size_t(c)];
      if (!t.empty())
        spec->noise[std::size_t(r)][std::size_t(c)] =
            parse_rate(t, *spec, source + ": the noise of " + spec->states[std::size_t(spec->dof + r)], true);
    }

  if (m.contains("response_range")) {
    const nlohmann::json& r = m["response_range"];
    if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number() || !(r[0].get<double>() > 0.0) ||
        !(r[1].get<double>() > r[0].get<double>()) || !std::isfinite(r[1].get<double>()))
      throw std::invalid_argument(source + ": \"response_range\" is [lower, upper], 0 < lower < upper (an Omega range)");
    spec->response_range = {r[0].get<double>(), r[1].get<double>()};
  }
  if (m.contains("guesses")) {
    const nlohmann::json& g = m["guesses"];
    if (!g.is_array()) throw std::invalid_argument(source + ": \"guesses\" is a list of phase-0 states");
    for (const nlohmann::json& p : g) {
      if (!p.is_array() || int(p.size()) != dim)
        throw std::invalid_argument(source + ": each guess is a state of " + std::to_string(dim) + " numbers");
      std::vector<double> x;
      for (const nlohmann::json& c : p) {
        if (!c.is_number() || !std::isfinite(c.get<double>()))
          throw std::invalid_argument(source + ": a guess holds finite numbers");
        x.push_back(c.get<double>());
      }
      spec->guesses.push_back(x);
    }
  }
  return spec;
}

nlohmann::json polynomial_json(const PolynomialSpec& spec, const std::vector<double>& values) {
  nlohmann::json j = {{"kind", "polynomial"}};
  const auto slice = [&](int from, int to) {
    return std::vector<std::string>(spec.states.begin() + from, spec.states.begin() + to);
  };
  j["coordinates"] = slice(0, spec.dof);
  j["velocities"] = slice(spec.dof, 2 * spec.dof);
  if (spec.aux) j["auxiliary"] = slice(2 * spec.dof, 2 * spec.dof + spec.aux);
  nlohmann::json p = nlohmann::json::object(), help = nlohmann::json::object();
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    p[spec.parameters[i]] = values[i];
    help[spec.parameters[i]] = spec.help[i];
  }
  j["parameters"] = p;
  nlohmann::json eq = nlohmann::json::object(), noise = nlohmann::json::object();
  const int rows = spec.dof + spec.aux;
  for (int r = 0; r < rows; ++r) {
    const std::string& n = spec.states[std::size_t(spec.dof + r)];
    eq[n] = spec.rate_text[std::size_t(r)];
    bool any = false;
    for (const std::string& t : spec.noise_text[std::size_t(r)]) any = any || !t.empty();
    if (any) {
      nlohmann::json row = nlohmann::json::array();
      for (const std::string& t : spec.noise_text[std::size_t(r)]) row.push_back(t.empty() ? "0" : t);
      noise[n] = row;
    }
  }
  j["equations"] = eq;
  j["noise"] = noise;
  j["help"] = help;
  if (std::isfinite(spec.response_range[0])) j["response_range"] = spec.response_range;
  if (!spec.guesses.empty()) j["guesses"] = spec.guesses;
  return j;
}

}  // namespace escapade
