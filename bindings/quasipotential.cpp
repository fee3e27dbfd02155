// escapade._core, the quasipotential part: minimum-action barriers and paths both ways, and the
// barrier from Monte Carlo rates. The computations release the GIL.
#include "escapade/mc/statistics.hpp"
#include "escapade/quasipotential/quasipotential.hpp"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <stdexcept>

namespace py = pybind11;
using namespace escapade;

namespace {

py::array_t<double> array(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

py::dict path_dict(const EscapePath& p) {
  py::dict d;
  d["t"] = array(p.t);
  d["x"] = array(p.x);
  d["v"] = array(p.v);
  d["u"] = array(p.u);
  d["action"] = array(p.action);
  return d;
}

Direction parse_direction(const std::string& d) {
  if (d == "high_to_low" || d == "high-to-low") return Direction::high_to_low;
  if (d == "low_to_high" || d == "low-to-high") return Direction::low_to_high;
  throw std::invalid_argument("direction must be 'high_to_low' or 'low_to_high', not '" + d + "'");
}

QuasipotentialSettings settings_for(const std::string& method, int steps_per_period, double launch_level, int grid) {
  if (method != "shooting" && method != "direct" && method != "both")
    throw std::invalid_argument("method must be 'shooting', 'direct' or 'both', not '" + method + "'");
  QuasipotentialSettings s;
  s.shooting = method != "direct";
  s.direct = method != "shooting";
  s.action_plot.steps_per_period = steps_per_period;
  s.action_plot.launch_level = launch_level;
  s.minimum_action.steps_per_period = grid;
  return s;
}

py::dict orbit_point(const PeriodicOrbit& o) {
  py::dict d;
  d["section_point"] = py::array_t<double>(2, o.y0.data());
  d["amplitude"] = o.amplitude;
  return d;
}

}  // namespace

void bind_quasipotential(py::module_& m) {
  m.def(
      "quasipotential",
      [](const Duffing& model, const std::string& direction, const std::string& method, int steps_per_period,
         double launch_level, int grid) {
        const Direction d = parse_direction(direction);
        const QuasipotentialSettings s = settings_for(method, steps_per_period, launch_level, grid);
        Quasipotential q;
        {
          py::gil_scoped_release release;
          q = quasipotential(model, d, s);
        }
        py::dict out;
        out["direction"] = d == Direction::high_to_low ? "high_to_low" : "low_to_high";
        out["Omega"] = model.Omega;
        out["barrier"] = q.barrier();
        out["start"] = orbit_point(q.start);
        out["destination"] = orbit_point(q.destination);
        out["saddle"] = orbit_point(q.saddle);
        if (q.has_shooting) {
          py::dict r;
          r["barrier"] = q.shooting.barrier;
          r["launch_angle"] = q.shooting.launch_angle;
          r["launch_phase"] = q.shooting.launch_phase;
          r["scan_barrier"] = q.shooting.scan_barrier;
          r["evaluations"] = q.shooting.evaluations;
          r["seconds"] = q.shooting.seconds;
          r["crossing_time"] = q.shooting.path.crossing_time;
          r["crossing_point"] = py::array_t<double>(2, q.shooting.path.crossing_point.data());
          r["path"] = path_dict(q.shooting.path);
          out["shooting"] = r;
        }
        if (q.has_direct) {
          py::dict r;
          r["barrier"] = q.direct.barrier;
          r["action_fine"] = q.direct.action_fine;
          r["action_half_step"] = q.direct.action_half_step;
          r["start_phase"] = q.direct.start_phase;
          r["horizon_periods"] = q.direct.horizon_periods;
          r["horizons"] = q.direct.horizons;
          r["actions"] = array(q.direct.actions);
          r["converged"] = q.direct.converged;
          r["seconds"] = q.direct.seconds;
          r["path"] = path_dict(q.direct.path);
          out["direct"] = r;
        }
        return out;
      },
      py::arg("model"), py::arg("direction") = "high_to_low", py::arg("method") = "both",
      py::arg("steps_per_period") = 128, py::arg("launch_level") = 1e-8, py::arg("grid") = 256,
      "The quasipotential barrier U from the start attractor ('high_to_low': the high one) to the saddle\n"
      "orbit at model.Omega, in the convention dv = f dt + sigma dW, S = 1/2 int (v' - f)^2 dt,\n"
      "rate ~ C exp(-U / sigma^2). method 'shooting' is the action plot (characteristics launched from\n"
      "the periodic Lyapunov solution, first crossing of the basin boundary, minimised over launch angle\n"
      "and phase), 'direct' the minimisation of the x-only action over a growing horizon; 'both' runs\n"
      "both, and 'barrier' is the lower (each is an upper bound on U; they agree to about 1e-5 at 0.9). Each result carries its most probable escape path (t, x, v, the\n"
      "control u and the action accumulated). Raises ValueError when the model is not bistable there.");

  m.def(
      "quasipotential_curve",
      [](const Duffing& model, int count, const std::string& method, const std::optional<py::function>& progress) {
        QuasipotentialSettings s = settings_for(method == "both" ? "direct" : method, 128, 1e-8, 256);
        QuasipotentialCurve c;
        {
          py::gil_scoped_release release;
          c = quasipotential_curve(model, count, s, [&](int done, int total) {
            py::gil_scoped_acquire acquire;
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            if (progress) (*progress)(done, total);
          });
        }
        py::dict out;
        out["omega"] = array(c.omega);
        out["high_to_low"] = array(c.high_to_low);
        out["low_to_high"] = array(c.low_to_high);
        out["jump_down"] = c.jump_down;
        out["jump_up"] = c.jump_up;
        out["method"] = c.method;
        out["seconds"] = c.seconds;
        return out;
      },
      py::arg("model"), py::arg("count") = 20, py::arg("method") = "direct", py::arg("progress") = py::none(),
      "Both barriers at `count` frequencies evenly inside the bistable range (between the continuation's\n"
      "jump-down and jump-up folds, ends excluded), by one method: 'direct' (the default, and the robust\n"
      "one) or 'shooting'. progress(done, count) is called after each frequency;\n"
      "Ctrl-C stops the run there with KeyboardInterrupt.");

  m.def(
      "barrier_fit",
      [](const std::vector<double>& sigma, const std::vector<double>& rate, std::optional<std::vector<double>> rate_low,
         std::optional<std::vector<double>> rate_high, std::optional<std::vector<double>> events, double confidence) {
        std::vector<double> error(rate.size());
        if (events) {
          if (events->size() != rate.size()) throw std::invalid_argument("events must match rate in length");
          for (std::size_t i = 0; i < error.size(); ++i) error[i] = (*events)[i] > 0 ? 1.0 / std::sqrt((*events)[i]) : 0.0;
        } else if (rate_low && rate_high) {
          if (rate_low->size() != rate.size() || rate_high->size() != rate.size())
            throw std::invalid_argument("rate_low and rate_high must match rate in length");
          const double z = normal_quantile(0.5 + 0.5 * confidence);
          for (std::size_t i = 0; i < error.size(); ++i)
            error[i] = (*rate_low)[i] > 0 ? std::log((*rate_high)[i] / (*rate_low)[i]) / (2.0 * z) : 0.0;
        } else {
          throw std::invalid_argument("give events, or rate_low and rate_high, for the weights");
        }
        const BarrierFit f = fit_barrier(sigma, rate, error, confidence);
        py::dict out;
        out["barrier"] = f.barrier;
        out["barrier_low"] = f.lower;
        out["barrier_high"] = f.upper;
        out["standard_error"] = f.standard_error;
        out["log_prefactor"] = f.log_prefactor;
        out["chi_square"] = f.chi_square;
        out["dof"] = f.dof;
        out["sigma"] = py::make_tuple(f.sigma_min, f.sigma_max);
        out["confidence"] = f.confidence;
        return out;
      },
      py::arg("sigma"), py::arg("rate"), py::arg("rate_low") = py::none(), py::arg("rate_high") = py::none(),
      py::arg("events") = py::none(), py::arg("confidence") = 0.95,
      "The barrier U from escape rates: the weighted least-squares line log lambda = log C - U / sigma^2.\n"
      "Weights from the events behind each rate (se of log lambda = 1 / sqrt(events)) or from the rates'\n"
      "confidence intervals. Returns U with its interval (barrier_low, barrier_high), log C, chi^2 and the\n"
      "sigma window (the slope depends on it: far from small noise the prefactor's sigma dependence biases U).");
}
