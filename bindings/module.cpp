// escapade._core: the library to Python, results as numpy arrays. Long runs release the GIL.
#include "escapade/basins/basins.hpp"
#include "escapade/io/atomic_file.hpp"
#include "escapade/models/duffing_analytic.hpp"
#include "escapade/continuation/frequency_response.hpp"
#include "escapade/mc/ensemble.hpp"
#include "escapade/mc/statistics.hpp"
#include "escapade/core/rng/normal_stream.hpp"
#include "escapade/sysid/fit.hpp"
#include "escapade/sysid/simulated_sweep.hpp"
#include "escapade/sysid/trial_protocol.hpp"
#include "escapade/version.hpp"
#include "watch.hpp"

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <stdexcept>

namespace py = pybind11;
using namespace escapade;
using bindings::Watch;
using bindings::watched;

namespace {

py::array_t<double> state_array(const State& y) {
  return py::array_t<double>(2, y.data());
}

py::array_t<double> vector_array(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

py::dict curve_dict(const AnalyticCurve& c) {
  py::dict d;
  d["amplitude"] = vector_array(c.amplitude);
  d["omega"] = vector_array(c.omega);
  d["sign"] = py::array_t<int>(c.sign.size(), c.sign.data());
  return d;
}

py::dict folds_dict(const AnalyticFolds& f) {
  py::dict d;
  d["omega"] = vector_array(f.omega);
  d["amplitude"] = vector_array(f.amplitude);
  return d;
}

py::dict orbit_dict(const PeriodicOrbit& o) {
  const py::array_t<std::complex<double>> mu(2, o.multipliers.data());
  py::array_t<double> m({2, 2});
  auto mm = m.mutable_unchecked<2>();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) mm(i, j) = o.monodromy(i, j);
  py::dict d;
  d["section_point"] = state_array(o.y0);
  d["monodromy"] = m;
  d["multipliers"] = mu;
  d["stability"] = to_string(o.stability);
  d["floquet_type"] = to_string(o.type);
  d["amplitude"] = o.amplitude;
  d["max_abs_x"] = o.max_abs_x;
  d["residual"] = o.residual;
  return d;
}

StartAttractor parse_start(const std::string& s) {
  if (s == "high") return StartAttractor::high;
  if (s == "low") return StartAttractor::low;
  throw std::invalid_argument("start must be 'high' or 'low', not '" + s + "'");
}

EnsembleSettings settings(double sigma, std::uint32_t trials, std::int64_t periods, double dt, std::uint64_t seed,
                          int threads, std::uint32_t first_trial) {
  EnsembleSettings s;
  s.sigma = sigma;
  s.trials = trials;
  s.periods = periods;
  s.dt = dt;
  s.seed = seed;
  s.threads = threads;
  s.first_trial = first_trial;
  return s;
}

py::dict problem_dict(const EscapeProblem& p) {
  py::dict d;
  d["high"] = orbit_dict(p.attractors.high);
  d["low"] = orbit_dict(p.attractors.low);
  d["saddle"] = orbit_dict(p.attractors.saddle);
  d["start"] = to_string(p.start);
  d["capture_center"] = state_array(p.detector.destination.center);
  d["capture_radius"] = p.detector.destination.radius;
  d["capture_safe"] = p.capture_check.safe;
  d["divergence_bound"] = p.detector.divergence_bound;
  return d;
}

// escape_mc's default: the rate's tail starts after three e-folding times of the start
// attractor's slowest Floquet multiplier (the trials have then spread into the quasi-stationary
// distribution, and the survival is exponential), and at the latest at half the horizon.
double default_tail_start(const EscapeProblem& p, std::int64_t periods) {
  const double mu = std::abs(p.start_orbit().multipliers[0]);
  const double relaxation = mu < 1.0 ? -1.0 / std::log(mu) : double(periods);
  return std::min(std::ceil(3.0 * relaxation), 0.5 * double(periods));
}

py::dict quantile_dict(const QuantileEstimate& q) {
  py::dict d;
  d["probability"] = q.probability;
  d["reached"] = q.reached;
  d["value"] = q.value;
  d["lower"] = q.lower;
  d["upper"] = q.upper;
  return d;
}

py::dict rate_dict(const RateEstimate& r) {
  py::dict d;
  d["rate"] = r.rate;
  d["lower"] = r.lower;
  d["upper"] = r.upper;
  d["tail_start"] = r.tail_start;
  d["events"] = r.events;
  d["exposure"] = r.exposure;
  d["confidence"] = r.confidence;
  return d;
}

py::dict statistics_dict(const std::vector<TrialResult>& trials, double tail_start, double confidence,
                         std::int64_t horizon, int bin_size, int draws, std::uint64_t seed) {
  const EscapeStatistics st = summarize(trials, tail_start, confidence);
  const SurvivalCurve km = kaplan_meier(trials);
  std::vector<double> grid;
  for (int i = 0; i <= 100; ++i) grid.push_back(double(horizon) * i / 100.0);
  const int bin = std::min<int>(bin_size, int(trials.size()));
  const ResampledSurvival rs = resampled_survival(trials, grid, bin, draws, seed);
  py::dict survival;
  survival["time"] = vector_array(km.time);
  survival["survival"] = vector_array(km.survival);
  survival["std_error"] = vector_array(km.std_error);
  survival["at_risk"] = py::array_t<int>(km.at_risk.size(), km.at_risk.data());
  survival["events"] = py::array_t<int>(km.events.size(), km.events.data());
  py::dict resampled;
  resampled["time"] = vector_array(rs.time);
  resampled["mean"] = vector_array(rs.mean);
  resampled["std_dev"] = vector_array(rs.std_dev);
  resampled["bin_size"] = rs.bin_size;
  resampled["draws"] = rs.draws;
  py::dict d;
  d["trials"] = st.trials;
  d["escaped"] = st.escaped;
  d["censored"] = st.censored;
  d["diverged"] = st.diverged;
  d["median"] = quantile_dict(st.median);
  d["lower_quartile"] = quantile_dict(st.lower_quartile);
  d["upper_quartile"] = quantile_dict(st.upper_quartile);
  d["rate"] = rate_dict(st.rate);
  d["survival"] = survival;
  d["survival_resampled"] = resampled;
  return d;
}

std::vector<TrialResult> trials_from_arrays(py::array_t<std::uint8_t> outcome, py::array_t<std::int64_t> periods) {
  if (outcome.ndim() != 1 || periods.ndim() != 1 || outcome.size() != periods.size())
    throw std::invalid_argument("outcome and periods must be 1-d arrays of the same length");
  std::vector<TrialResult> t(std::size_t(outcome.size()));
  const auto oc = outcome.unchecked<1>();
  const auto pe = periods.unchecked<1>();
  for (py::ssize_t i = 0; i < outcome.size(); ++i) {
    if (oc(i) > 2) throw std::invalid_argument("outcome codes are 0 escaped, 1 censored, 2 diverged");
    if (pe(i) < 0) throw std::invalid_argument("periods must be >= 0");
    t[std::size_t(i)] = TrialResult{std::uint32_t(i), Outcome(oc(i)), pe(i), 0.0, 0.0};
  }
  return t;
}

py::dict model_dict(const Duffing& m) {
  py::dict d;
  d["eta"] = m.eta;
  d["alpha"] = m.alpha;
  d["beta"] = m.beta;
  d["F"] = m.F;
  d["Omega"] = m.Omega;
  return d;
}

py::dict ensemble(const Duffing& model, double sigma, std::uint32_t trials, std::int64_t periods, double dt,
                  std::uint64_t seed, int threads, const std::string& start, double capture_radius,
                  std::uint32_t first_trial, double tail_start, const py::object& progress) {
  const EnsembleSettings s = settings(sigma, trials, periods, dt, seed, threads, first_trial);
  validate(s, model);
  const StartAttractor from = parse_start(start);
  EscapeProblem problem;
  EnsembleRun run;
  EnsembleProgress p;
  p.total = std::int64_t(trials) * periods;  // known now, so the bar has its length from the start
  const std::int64_t total = p.total;
  watched(
      [&] {
        problem = make_escape_problem(model, from, capture_radius);
        if (!p.cancel) run = run_ensemble(problem, s, &p);  // the set-up (about a second) does not poll
        return 0;
      },
      Watch{&p.done, &total, &p.cancel}, progress);
  const std::size_t n = run.trials.size();
  py::array_t<std::uint32_t> trial(n);
  py::array_t<std::uint8_t> outcome(n);
  py::array_t<std::int64_t> when(n);
  py::array_t<double> x(n), v(n);
  auto tr = trial.mutable_unchecked<1>();
  auto oc = outcome.mutable_unchecked<1>();
  auto pe = when.mutable_unchecked<1>();
  auto xs = x.mutable_unchecked<1>();
  auto vs = v.mutable_unchecked<1>();
  for (std::size_t i = 0; i < n; ++i) {
    const TrialResult& t = run.trials[i];
    tr(i) = t.trial;
    oc(i) = std::uint8_t(t.outcome);
    pe(i) = t.periods;
    xs(i) = t.x;
    vs(i) = t.v;
  }
  const double tail = tail_start >= 0.0 ? tail_start : default_tail_start(problem, periods);
  py::dict set;
  set["model"] = model_dict(model);
  set["sigma"] = sigma;
  set["trials"] = trials;
  set["first_trial"] = first_trial;
  set["periods"] = periods;
  set["dt"] = dt;
  set["dt_eff"] = run.grid.dt;
  set["steps_per_period"] = run.grid.steps_per_period;
  set["seed"] = seed;
  set["start"] = start;
  set["scheme"] = "euler-maruyama";
  set["noise"] = "philox4x32-10";
  set["tail_start"] = tail;
  set["version"] = version;
  py::dict d;
  d["trial"] = trial;
  d["outcome"] = outcome;
  d["periods"] = when;
  d["x"] = x;
  d["v"] = v;
  d["dt_eff"] = run.grid.dt;
  d["steps_per_period"] = run.grid.steps_per_period;
  d["problem"] = problem_dict(problem);
  d["settings"] = set;
  d["statistics"] = statistics_dict(run.trials, tail, 0.95, periods, 50, 10, seed);
  return d;
}

py::dict replay(const Duffing& model, double sigma, std::uint32_t trial, std::int64_t periods, double dt,
                std::uint64_t seed, const std::string& start, double capture_radius) {
  const EnsembleSettings s = settings(sigma, 1, periods, dt, seed, 1, trial);
  validate(s, model);
  const StartAttractor from = parse_start(start);
  const TrialReplay r = watched(
      [&] { return replay_trial(make_escape_problem(model, from, capture_radius), s, trial); }, Watch{}, py::none());
  py::array_t<double> points({py::ssize_t(r.section_points.size()), py::ssize_t(2)});
  auto pts = points.mutable_unchecked<2>();
  for (std::size_t i = 0; i < r.section_points.size(); ++i) {
    pts(i, 0) = r.section_points[i][0];
    pts(i, 1) = r.section_points[i][1];
  }
  py::dict d;
  d["outcome"] = to_string(r.result.outcome);
  d["periods"] = r.result.periods;
  d["section_points"] = points;
  return d;
}

py::dict response_dict(const FrequencyResponse& r) {
  const std::size_t n = r.points.size();
  py::array_t<double> omega(n), x0(n), v0(n), amplitude(n), max_abs_x(n);
  py::array_t<std::complex<double>> mu({py::ssize_t(n), py::ssize_t(2)});
  auto om = omega.mutable_unchecked<1>();
  auto xs = x0.mutable_unchecked<1>();
  auto vs = v0.mutable_unchecked<1>();
  auto am = amplitude.mutable_unchecked<1>();
  auto mx = max_abs_x.mutable_unchecked<1>();
  auto mm = mu.mutable_unchecked<2>();
  py::list stability, branch;
  for (std::size_t i = 0; i < n; ++i) {
    const ResponsePoint& p = r.points[i];
    om(i) = p.omega;
    xs(i) = p.orbit.y0[0];
    vs(i) = p.orbit.y0[1];
    am(i) = p.orbit.amplitude;
    mx(i) = p.orbit.max_abs_x;
    mm(i, 0) = p.orbit.multipliers[0];
    mm(i, 1) = p.orbit.multipliers[1];
    stability.append(to_string(p.orbit.stability));
    branch.append(p.branch);
  }
  auto specials = [&](const std::vector<SpecialPoint>& points) {
    py::list out;
    for (const SpecialPoint& p : points) {
      py::dict d = orbit_dict(p.orbit);
      d["name"] = p.name;
      d["omega"] = p.omega;
      d["f_hz"] = p.omega * r.settings.f_n;
      out.append(d);
    }
    return out;
  };
  py::dict d;
  d["omega"] = omega;
  d["f_hz"] = py::array_t<double>(omega.attr("__mul__")(r.settings.f_n));
  d["x0"] = x0;
  d["v0"] = v0;
  d["amplitude"] = amplitude;
  d["max_abs_x"] = max_abs_x;
  d["multipliers"] = mu;
  d["stability"] = stability;
  d["branch"] = branch;
  d["folds"] = specials(r.folds);
  d["period_doublings"] = specials(r.period_doublings);
  d["f_n"] = r.settings.f_n;
  d["complete"] = r.complete;
  return d;
}

py::dict fit_dict(const FitResult& f) {
  py::dict values, errors;
  for (std::size_t k = 0; k < f.names.size(); ++k) {
    values[py::str(f.names[k])] = f.values[k];
    errors[py::str(f.names[k])] = f.std_errors[k];
  }
  py::dict d;
  d["step"] = f.step;
  d["algorithm"] = f.algorithm;
  d["values"] = values;
  d["std_errors"] = errors;
  d["cost"] = f.cost;
  d["rms"] = f.rms;
  d["evaluations"] = f.evaluations;
  d["stop_reason"] = f.stop_reason;
  d["model"] = f.model;
  return d;
}

SweepData sweep_from_arrays(py::array_t<double> omega, py::array_t<double> amplitude, py::array_t<int> sign) {
  if (omega.size() != amplitude.size() || omega.size() != sign.size())
    throw std::invalid_argument("omega, amplitude and sign must have the same length");
  SweepData d;
  for (py::ssize_t i = 0; i < omega.size(); ++i) {
    d.omega.push_back(omega.at(i));
    d.amplitude.push_back(amplitude.at(i));
    d.sign.push_back(sign.at(i) > 0 ? +1 : -1);
  }
  d.a_p = 1.0;
  return d;
}

}  // namespace

void bind_quasipotential(py::module_& m);

PYBIND11_MODULE(_core, m) {
  m.doc() = "escapade: noise-induced transitions in periodically forced nonlinear oscillators";
  m.attr("__version__") = version;

  py::class_<Duffing>(m, "Duffing", "x'' + eta x' + alpha x + beta x^3 = F cos(Omega t) + sigma xi")
      .def(py::init([](double eta, double alpha, double beta, double F, double Omega) {
             return Duffing{eta, alpha, beta, F, Omega};
           }),
           py::arg("eta") = 0.009, py::arg("alpha") = 1.0, py::arg("beta") = -0.48, py::arg("F") = 0.007,
           py::arg("Omega") = 0.9)
      .def_readwrite("eta", &Duffing::eta)
      .def_readwrite("alpha", &Duffing::alpha)
      .def_readwrite("beta", &Duffing::beta)
      .def_readwrite("F", &Duffing::F)
      .def_readwrite("Omega", &Duffing::Omega)
      .def_property_readonly("period", &Duffing::period)
      .def("__repr__", [](const Duffing& d) {
        return "Duffing(eta=" + py::repr(py::float_(d.eta)).cast<std::string>() +
               ", alpha=" + py::repr(py::float_(d.alpha)).cast<std::string>() +
               ", beta=" + py::repr(py::float_(d.beta)).cast<std::string>() +
               ", F=" + py::repr(py::float_(d.F)).cast<std::string>() +
               ", Omega=" + py::repr(py::float_(d.Omega)).cast<std::string>() + ")";
      });

  m.def(
      "periodic_orbits",
      [](const Duffing& model, int steps_per_period) {
        ShootingOptions opt;
        opt.steps_per_period = steps_per_period;
        py::list out;
        for (const PeriodicOrbit& o : watched([&] { return find_period_one_orbits(model, opt); }, Watch{}, py::none()))
          out.append(orbit_dict(o));
        return out;
      },
      py::arg("model"), py::arg("steps_per_period") = 2048,
      "All period-1 orbits found by shooting from harmonic-balance guesses, sorted by amplitude.");

  m.def(
      "shoot",
      [](const Duffing& model, py::array_t<double> guess, int steps_per_period) -> py::object {
        if (guess.size() != 2) throw std::invalid_argument("guess must hold (x, v)");
        ShootingOptions opt;
        opt.steps_per_period = steps_per_period;
        const auto g = guess.unchecked<1>();
        const auto o = shoot(model, State(g(0), g(1)), opt);
        if (!o) return py::none();
        return orbit_dict(*o);
      },
      py::arg("model"), py::arg("guess"), py::arg("steps_per_period") = 2048,
      "Newton on the period map from a section point; None if it does not converge.");

  m.def(
      "attractors",
      [](const Duffing& model, const std::string& start, double capture_radius) {
        const StartAttractor from = parse_start(start);
        return problem_dict(
            watched([&] { return make_escape_problem(model, from, capture_radius); }, Watch{}, py::none()));
      },
      py::arg("model"), py::arg("start") = "high", py::arg("capture_radius") = 0.0,
      "The high and low attractors, the saddle, and the destination's capture ball; ValueError without bistability.");

  m.def("run_ensemble", &ensemble, py::arg("model"), py::arg("sigma"), py::arg("trials") = 200,
        py::arg("periods") = 5000, py::arg("dt") = 1e-4, py::arg("seed") = 1, py::arg("threads") = 0,
        py::arg("start") = "high", py::arg("capture_radius") = 0.0, py::arg("first_trial") = 0,
        py::arg("tail_start") = -1.0, py::arg("progress") = py::none(),
        "Monte Carlo escape trials; outcome codes 0 escaped, 1 censored, 2 diverged. Releases the GIL;\n"
        "progress(done, total) is called in trial-periods a few times a second; Ctrl-C stops the run.");

  m.def(
      "escape_statistics",
      [](py::array_t<std::uint8_t> outcome, py::array_t<std::int64_t> periods, double tail_start, double confidence,
         int bin_size, int draws, std::uint64_t seed) {
        const std::vector<TrialResult> t = trials_from_arrays(outcome, periods);
        std::int64_t horizon = 0;
        for (const TrialResult& r : t) horizon = std::max(horizon, r.periods);
        return statistics_dict(t, tail_start, confidence, horizon, bin_size, draws, seed);
      },
      py::arg("outcome"), py::arg("periods"), py::arg("tail_start"), py::arg("confidence") = 0.95,
      py::arg("bin_size") = 50, py::arg("draws") = 10, py::arg("seed") = 0,
      "escape_mc's statistics of trials given as outcome codes and periods: counts, median and quartiles\n"
      "(Brookmeyer-Crowley intervals), the escape rate from the exponential tail after tail_start (Poisson\n"
      "interval), the Kaplan-Meier survival and the paper's resampled P_H(t).");

  m.def("replay_trial", &replay, py::arg("model"), py::arg("sigma"), py::arg("trial"), py::arg("periods") = 5000,
        py::arg("dt") = 1e-4, py::arg("seed") = 1, py::arg("start") = "high", py::arg("capture_radius") = 0.0,
        "One trial alone, with its section point after every period.");

  m.def(
      "frequency_response",
      [](const Duffing& model, double omega_min, double omega_max, double f_n, double max_step, int steps_per_period) {
        ContinuationSettings s;
        s.omega_min = omega_min;
        s.omega_max = omega_max;
        s.f_n = f_n;
        s.max_step = max_step;
        s.steps_per_period = steps_per_period;
        return response_dict(watched([&] { return continue_frequency_response(model, s); }, Watch{}, py::none()));
      },
      py::arg("model"), py::arg("omega_min") = 0.75, py::arg("omega_max") = 1.05, py::arg("f_n") = 20.0,
      py::arg("max_step") = 0.02, py::arg("steps_per_period") = 1024,
      "The period-1 frequency response by pseudo-arclength continuation: arrays along the curve, the folds\n"
      "(jump-up, jump-down) and period doublings.");

  m.def(
      "basins",
      [](const Duffing& model, int nx, int nv, double x_min, double x_max, double v_min, double v_max, double phase,
         int max_periods, int steps_per_period, int threads, const py::object& progress) {
        BasinSettings s;
        s.nx = nx;
        s.nv = nv;
        s.x_min = x_min;
        s.x_max = x_max;
        s.v_min = v_min;
        s.v_max = v_max;
        s.phase = phase;
        s.max_periods = max_periods;
        s.steps_per_period = steps_per_period;
        s.threads = threads;
        validate(s);
        std::atomic<std::int64_t> done{0};
        std::atomic<bool> cancel{false};
        const std::int64_t total = std::int64_t(nx) * nv;
        const BasinResult r = watched(
            [&] {
              std::vector<PeriodicOrbit> stable;
              for (const PeriodicOrbit& o : continued_orbits(model))
                if (o.stability == Stability::stable) stable.push_back(o);
              if (stable.empty()) throw std::invalid_argument("no stable period-1 orbit at this Omega");
              return compute_basins(model, stable, s, &done, &cancel);
            },
            Watch{&done, &total, &cancel}, progress);
        py::array_t<std::uint8_t> labels({py::ssize_t(nv), py::ssize_t(nx)});
        std::copy(r.labels.begin(), r.labels.end(), labels.mutable_data());
        py::list attractors, legend;
        for (const BasinAttractor& a : r.attractors) {
          py::dict d;
          d["name"] = a.name;
          d["section_point"] = state_array(a.section_point);
          d["capture_radius"] = a.capture_radius;
          attractors.append(d);
          legend.append(a.name);
        }
        legend.append("diverged");
        legend.append("undetermined");
        py::dict d;
        d["labels"] = labels;
        d["x"] = vector_array(r.x);
        d["v"] = vector_array(r.v);
        d["attractors"] = attractors;
        d["legend"] = legend;
        d["fractions"] = vector_array(r.fractions);
        d["section_phase"] = r.section_phase;
        d["seconds"] = r.seconds;
        return d;
      },
      py::arg("model"), py::arg("nx") = 401, py::arg("nv") = 401, py::arg("x_min") = -1.5, py::arg("x_max") = 1.5,
      py::arg("v_min") = -1.5, py::arg("v_max") = 1.5, py::arg("phase") = 0.0, py::arg("max_periods") = 3000,
      py::arg("steps_per_period") = 128, py::arg("threads") = 0, py::arg("progress") = py::none(),
      "Basins of attraction on the section at `phase`: labels[i, j] for (x[j], v[i]), one label per stable\n"
      "orbit (see 'legend'), then diverged, then undetermined. Releases the GIL; progress(done, total) counts\n"
      "decided grid points; Ctrl-C stops the run.");

  m.def(
      "read_sweep",
      [](const std::string& path, double f_n, double a_p) {
        SweepReadOptions o;
        o.f_n = f_n;
        o.a_p = a_p;
        const SweepData d = read_sweep_csv(path, o);
        py::dict r;
        r["omega"] = vector_array(d.omega);
        r["amplitude"] = vector_array(d.amplitude);
        r["sign"] = py::array_t<int>(d.sign.size(), d.sign.data());
        r["a_p"] = d.a_p;
        r["branches_from_direction"] = d.branches_from_direction;
        return r;
      },
      py::arg("path"), py::arg("f_n") = 20.0, py::arg("a_p") = 0.0,
      "A sweep CSV as arrays: omega, amplitude (divided by a_p) and the branch sign (+1 high, -1 low).");
  m.def(
      "fit_analytic",
      [](py::array_t<double> omega, py::array_t<double> amplitude, py::array_t<int> sign) {
        return fit_dict(fit_analytic(sweep_from_arrays(omega, amplitude, sign)));
      },
      py::arg("omega"), py::arg("amplitude"), py::arg("sign"),
      "Step 1: the paper's analytic fit (Nayfeh's curve, eta = F0) with NLopt.");
  m.def(
      "fit_numerical",
      [](py::array_t<double> omega, py::array_t<double> amplitude, py::array_t<int> sign, const Duffing& start) {
        const SweepData d = sweep_from_arrays(omega, amplitude, sign);
        return fit_dict(watched([&] { return fit_numerical(d, start); }, Watch{}, py::none()));
      },
      py::arg("omega"), py::arg("amplitude"), py::arg("sign"), py::arg("start"),
      "Step 2: (beta, F, eta) refined against the continued response with NLopt BOBYQA, from `start`.");

  m.def(
      "simulate_sweep",
      [](const Duffing& model, double f_high_hz, double f_low_hz, int frequencies, double f_n, double sigma,
         double measurement_noise, std::uint64_t seed, const std::string& csv_path) {
        SweepSettings s;
        s.f_high_hz = f_high_hz;
        s.f_low_hz = f_low_hz;
        s.frequencies = frequencies;
        s.f_n = f_n;
        s.sigma = sigma;
        s.measurement_noise = measurement_noise;
        s.seed = seed;
        const std::vector<SweepSample> samples = watched([&] { return simulate_sweep(model, s); }, Watch{}, py::none());
        if (!csv_path.empty()) {
          AtomicFile file(csv_path);
          write_sweep_csv(file.stream(), samples, sweep_settings_json(model, s));
          file.commit();
        }
        std::vector<double> f, omega, amplitude;
        py::list direction, branch;
        for (const SweepSample& x : samples) {
          f.push_back(x.f_hz);
          omega.push_back(x.omega);
          amplitude.push_back(x.amplitude);
          direction.append(x.direction);
          branch.append(x.branch);
        }
        py::dict d;
        d["f_hz"] = vector_array(f);
        d["omega"] = vector_array(omega);
        d["amplitude"] = vector_array(amplitude);
        d["direction"] = direction;
        d["branch"] = branch;
        return d;
      },
      py::arg("model"), py::arg("f_high_hz") = 20.0, py::arg("f_low_hz") = 15.0, py::arg("frequencies") = 51,
      py::arg("f_n") = 20.0, py::arg("sigma") = 0.0, py::arg("measurement_noise") = 0.0, py::arg("seed") = 1,
      py::arg("csv_path") = "",
      "A quasi-static sweep down then up (the experiment's protocol); with csv_path, also written in sysid's\n"
      "input format.");
  m.def(
      "trial_protocol",
      [](const Duffing& model, double sigma, std::uint64_t seed, std::uint32_t trial, double dt) {
        ProtocolSettings s;
        s.sigma = sigma;
        s.seed = seed;
        s.trial = trial;
        s.dt = dt;
        const ProtocolRun r = watched([&] { return simulate_trial_protocol(model, s); }, Watch{}, py::none());
        py::dict d;
        d["t_s"] = vector_array(r.t_s);
        d["x"] = vector_array(r.x);
        d["f_hz"] = vector_array(r.f_hz);
        d["sigma"] = vector_array(r.sigma);
        d["envelope_t_s"] = vector_array(r.envelope_t_s);
        d["envelope"] = vector_array(r.envelope);
        d["escape_time_s"] = r.escape_time_s;
        d["escape_periods_after_noise"] = r.escape_periods_after_noise;
        d["high_amplitude"] = r.high_amplitude;
        d["low_amplitude"] = r.low_amplitude;
        d["threshold"] = r.threshold;
        return d;
      },
      py::arg("model"), py::arg("sigma") = 0.0045, py::arg("seed") = 1, py::arg("trial") = 0, py::arg("dt") = 1e-3,
      "The experiment's trial: ramp 20 -> 18 Hz over 40 s, hold, noise on at 70 s, end at 225 s (seconds via\n"
      "f_n = 20 Hz); the time series and the escape seen from the amplitude envelope.");

  m.def(
      "continued_orbits",
      [](const Duffing& model) {
        py::list out;
        for (const PeriodicOrbit& o : watched([&] { return continued_orbits(model); }, Watch{}, py::none()))
          out.append(orbit_dict(o));
        return out;
      },
      py::arg("model"), "Every period-1 orbit at model.Omega, located on the continued curve (robust near folds).");

  m.def(
      "nayfeh_curve",
      [](double beta, double F0, double eta, int points) { return curve_dict(nayfeh_curve(beta, F0, eta, points)); },
      py::arg("beta"), py::arg("F0"), py::arg("eta"), py::arg("points") = 2000,
      "Nayfeh's first-order curve Omega = 1 + 3/8 beta A^2 +- sqrt(F0^2/(4A^2) - eta^2/4).");
  m.def(
      "nayfeh_folds", [](double beta, double F0, double eta) { return folds_dict(nayfeh_folds(beta, F0, eta)); },
      py::arg("beta"), py::arg("F0"), py::arg("eta"), "The folds of Nayfeh's curve.");
  m.def(
      "harmonic_balance_curve",
      [](const Duffing& model, int points) { return curve_dict(harmonic_balance_curve(model, points)); },
      py::arg("model"), py::arg("points") = 2000,
      "Single-term harmonic balance keeping the full alpha - Omega^2 term.");
  m.def(
      "harmonic_balance_folds",
      [](const Duffing& model, double omega_min, double omega_max) {
        return folds_dict(harmonic_balance_folds(model, omega_min, omega_max));
      },
      py::arg("model"), py::arg("omega_min") = 0.3, py::arg("omega_max") = 2.0, "The folds of the harmonic-balance curve.");

  m.def(
      "normals",
      [](std::uint64_t seed, std::uint32_t trial, std::uint64_t steps_per_period, std::uint64_t first_step,
         std::size_t count) {
        if (steps_per_period == 0) throw std::invalid_argument("steps_per_period must be positive");
        py::array_t<double> out(count);
        normals_for_trial(seed, trial, Stream::sde, steps_per_period, first_step, count, out.mutable_data());
        return out;
      },
      py::arg("seed"), py::arg("trial"), py::arg("steps_per_period"), py::arg("first_step"), py::arg("count"),
      "The standard normals that trial `trial` uses at its steps first_step .. first_step+count-1, on a grid\n"
      "of steps_per_period steps per forcing period (the noise is counted by period and step within it).");

  bind_quasipotential(m);
}
