#pragma once
// The SDE schemes a run can pick by name (escape_mc --scheme, Python scheme=): one line each.
#include "escapade/core/sde/splitting.hpp"
#include "escapade/core/sde/steppers.hpp"

#include <stdexcept>
#include <string>

#define ESCAPADE_SCHEMES(X)  \
  X(EulerMaruyama)           \
  X(SemiImplicitEulerMaruyama) \
  X(OuStrang)                \
  X(Baoab)

namespace escapade {

namespace detail {
// Enough of a system to name a scheme: a scheme's name does not depend on the system.
struct AnySystem {
  static constexpr int dof = 1, dim = 2, noise_dim = 1, forcing_dim = 1;
};
}  // namespace detail

template <template <class> class Scheme>
struct SchemeTag {
  template <class S>
  using type = Scheme<S>;
  static constexpr const char* name = Scheme<detail::AnySystem>::name;
};

// f(SchemeTag<Scheme>{}) for every scheme, in the order above.
template <class F>
void for_each_scheme(F&& f) {
#define ESCAPADE_VISIT_SCHEME(Sc) f(SchemeTag<Sc>{});
  ESCAPADE_SCHEMES(ESCAPADE_VISIT_SCHEME)
#undef ESCAPADE_VISIT_SCHEME
}

// The scheme names, comma-separated, for help texts and errors.
inline std::string scheme_names() {
  std::string out;
  for_each_scheme([&](auto tag) { out += std::string(out.empty() ? "" : ", ") + decltype(tag)::name; });
  return out;
}

// std::invalid_argument unless `name` is a scheme's.
inline void check_scheme(const std::string& name) {
  bool known = false;
  for_each_scheme([&](auto tag) { known = known || name == decltype(tag)::name; });
  if (!known) throw std::invalid_argument("unknown scheme '" + name + "' (escapade has " + scheme_names() + ")");
}

}  // namespace escapade
