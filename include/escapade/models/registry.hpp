#pragma once
// The models escapade ships, one registration line each: the library is explicitly instantiated
// for every model listed here, and the commands (--system KIND) and Python take them by kind.
// Adding a model is its header and one line below.
//
// A build for one model of a user's own (CMake -DESCAPADE_USER_MODEL=Type
// -DESCAPADE_USER_MODEL_HEADER=path, docs/howto/new_model.md) instantiates the library for the
// paper's Duffing, which the commands' defaults and system identification use, and that model only.
#include "escapade/models/duffing.hpp"
#include "escapade/models/duffing_array.hpp"
#include "escapade/models/filtered_noise.hpp"
#include "escapade/models/helmholtz.hpp"
#include "escapade/models/function_model.hpp"
#include "escapade/models/polynomial.hpp"
#ifdef ESCAPADE_USER_MODEL_HEADER
#include ESCAPADE_USER_MODEL_HEADER
#endif

#include <stdexcept>
#include <string>
#include <utility>

#ifdef ESCAPADE_USER_MODEL
#define ESCAPADE_MODELS(X) \
  X(Duffing)               \
  X(ESCAPADE_USER_MODEL)
#else
#define ESCAPADE_MODELS(X) \
  X(Duffing)               \
  X(DuffingOU)             \
  X(DuffingBandpass)       \
  X(Helmholtz)             \
  X(DuffingArray2)         \
  X(DuffingArray3)         \
  X(Polynomial1)           \
  X(Polynomial2)           \
  X(Polynomial1W)           \
  X(PythonModel1)           \
  X(PythonModel2)
#endif

namespace escapade {

// The run-time model's shapes (a one-word name each, for the macros).
using Polynomial1 = Polynomial<1, 0>;
using Polynomial2 = Polynomial<2, 0>;
using Polynomial1W = Polynomial<1, 1>;
// The function model's (models/function_model.hpp): accelerations from a Python function.
using PythonModel1 = FunctionModel<1>;
using PythonModel2 = FunctionModel<2>;

template <class S>
struct ModelTag {
  using type = S;
};

// f(ModelTag<S>{}) for every shipped model, in the order above.
template <class F>
void for_each_model(F&& f) {
#define ESCAPADE_VISIT_MODEL(M) \
  static_assert(check_system<M>()); \
  f(ModelTag<M>{});
  ESCAPADE_MODELS(ESCAPADE_VISIT_MODEL)
#undef ESCAPADE_VISIT_MODEL
}

// The kinds, comma-separated, for help texts and errors.
inline std::string model_kinds() {
  std::string out;
  for_each_model([&](auto tag) { out += std::string(out.empty() ? "" : ", ") + decltype(tag)::type::kind; });
  return out;
}

// f(ModelTag<S>{}) for the model of that kind, returning what f returns; std::invalid_argument
// for an unknown kind.
template <class R, class F>
R with_model_kind(const std::string& kind, F&& f) {
  bool found = false;
  R result{};
  for_each_model([&](auto tag) {
    if (!found && kind == decltype(tag)::type::kind) {
      found = true;
      result = f(tag);
    }
  });
  if (!found) throw std::invalid_argument("unknown system '" + kind + "' (escapade ships " + model_kinds() + ")");
  return result;
}

}  // namespace escapade
