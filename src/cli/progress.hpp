#pragma once
// The one progress line every escapade command draws on a terminal's stderr.
#include <cstdio>

namespace escapade::cli {

inline void draw_progress(double fraction, double seconds) {
  const int bar = int(30 * fraction);
  std::fprintf(stderr, "\r[%.*s%*s] %5.1f%%  %6.0f s elapsed, ~%.0f s left ", bar, "##############################",
               30 - bar, "", 100 * fraction, seconds, fraction > 0 ? seconds * (1 - fraction) / fraction : 0.0);
  std::fflush(stderr);
}

inline void clear_progress() { std::fprintf(stderr, "\r%80s\r", ""); }

}  // namespace escapade::cli
