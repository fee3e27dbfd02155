#pragma once
// Counter-based standard normals: Philox4x32-10 (Random123) keyed by (seed, trial) and counted
// by forcing period and step within it, so any draw of any trial is a pure function of (seed,
// trial, period, step, stream): trials can run on any thread in any order, a lane that finishes
// its trial can take the next one at any section crossing, and one trial can be replayed alone.
//
// Layout of one Philox call:   key     = (trial, seed low 32 bits)
//                              counter = (group, period, seed high 32 bits, stream)
// and its four 32-bit words give the normals of steps 4*group .. 4*group+3 of that period (the
// trial's own period count, from 0) by Box-Muller on the pairs (w0, w1) and (w2, w3). The transform uses its own polynomial log and sincos (no libm, no
// std::*_distribution), so the draws are the same on every standard library.
#include <Random123/philox.h>

#include <cstdint>
#include <cstring>

// The AVX-512 rounds are compiled whatever the build's instruction set (x86-64 with GCC or Clang)
// and chosen at run time when the CPU has AVX-512, so a portable build keeps the speed.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ESCAPADE_X86_DISPATCH 1
#include <immintrin.h>
#define ESCAPADE_AVX512 __attribute__((target("avx512f")))
#endif

namespace escapade {

// Independent purposes draw from separate streams of the same (seed, trial) key.
enum class Stream : std::uint32_t { sde = 0, resampling = 1, initial_state = 2 };

// Trials advance in lockstep blocks of this many lanes (two AVX-512 registers of doubles, enough
// independent chains to hide the latency of a step); every kernel that draws noise uses it.
inline constexpr int noise_lanes = 16;

namespace detail {

// a * b + c rounded once. The build turns off the compiler's own contraction (results would
// depend on the instruction set); the transform writes its fused operations out, as the
// vectorised kernel does them.
inline float fused(float a, float b, float c) { return __builtin_fmaf(a, b, c); }

// The transform runs in single precision, 16 lanes to an AVX-512 register: a normal carries 24
// significant bits, ample for an increment sigma sqrt(dt) z whose discretisation error is O(dt),
// and the radius uses all 32 bits of its word, so the tail reaches |z| = 6.66.

// ln(u) for u in (0, 1]: u = m 2^e with m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh(s), s = (m-1)/(m+1),
// |s| <= 0.1716; the odd series to s^9 is accurate to 3e-8 relative.
inline float log_unit(float u) {
  std::uint32_t b;
  std::memcpy(&b, &u, sizeof b);
  std::int32_t e = std::int32_t((b >> 23) & 0xff) - 127;
  const std::uint32_t mb = (b & 0x007fffffu) | 0x3f800000u;
  float m;
  std::memcpy(&m, &mb, sizeof m);
  const bool big = m > 1.41421356f;
  m = big ? 0.5f * m : m;
  e = big ? e + 1 : e;
  const float s = (m - 1.0f) / (m + 1.0f);
  const float s2 = s * s;
  float p = 1.0f / 9;
  p = fused(p, s2, 1.0f / 7);
  p = fused(p, s2, 1.0f / 5);
  p = fused(p, s2, 1.0f / 3);
  p = fused(p, s2, 1.0f);
  return fused(float(e), 0.693147181f, 2.0f * s * p);
}

// cos and sin of 2 pi u for u in [0, 1): reduce to the nearest quarter turn, Taylor series on
// |theta| <= pi/4 (to theta^9 and theta^10), then rotate by the quadrant.
inline void sincos_turn(float u, float& c_out, float& s_out) {
  const float q = float(std::int32_t(fused(4.0f, u, 0.5f)));  // 0..4
  const float r = fused(-0.25f, q, u);                          // [-1/8, 1/8]
  const float t = 6.28318531f * r;
  const float t2 = t * t;
  float s = 1.0f / 362880.0f;          //  1/9!
  s = fused(s, t2, -1.0f / 5040.0f);   // -1/7!
  s = fused(s, t2, 1.0f / 120.0f);     //  1/5!
  s = fused(s, t2, -1.0f / 6.0f);      // -1/3!
  s = fused(t * t2, s, t);
  float c = -1.0f / 3628800.0f;        // -1/10!
  c = fused(c, t2, 1.0f / 40320.0f);   //  1/8!
  c = fused(c, t2, -1.0f / 720.0f);    // -1/6!
  c = fused(c, t2, 1.0f / 24.0f);      //  1/4!
  c = fused(c, t2, -0.5f);             // -1/2!
  c = fused(t2, c, 1.0f);
  const int quadrant = int(q) & 3;
  c_out = quadrant == 0 ? c : quadrant == 1 ? -s : quadrant == 2 ? -c : s;
  s_out = quadrant == 0 ? s : quadrant == 1 ? c : quadrant == 2 ? -s : -c;
}

// Two words to two independent N(0, 1): radius from the first (u in (0, 1], never 0), angle from
// the second.
inline void box_muller(std::uint32_t w_radius, std::uint32_t w_angle, float& z0, float& z1) {
  const float u = fused(float(w_radius), 0x1p-32f, 0x1p-33f);
  const float l = log_unit(u);
  const float r = __builtin_sqrtf(l < 0.0f ? -2.0f * l : 0.0f);
  float c, s;
  sincos_turn(float(w_angle >> 8) * 0x1p-24f, c, s);
  z0 = r * c;
  z1 = r * s;
}

}  // namespace detail

// Philox4x32-10 on plain words, so that a loop over lanes vectorises (Random123's array types
// pass through memory and defeat the vectoriser). Same function as r123::Philox4x32, which the
// tests check word for word, together with Random123's published known-answer vectors.
inline void philox4x32_10(std::uint32_t& c0, std::uint32_t& c1, std::uint32_t& c2, std::uint32_t& c3,
                          std::uint32_t k0, std::uint32_t k1) {
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      k0 += 0x9E3779B9u;
      k1 += 0xBB67AE85u;
    }
    const std::uint64_t p0 = std::uint64_t(0xD2511F53u) * c0;
    const std::uint64_t p1 = std::uint64_t(0xCD9E8D57u) * c2;
    const std::uint32_t n0 = std::uint32_t(p1 >> 32) ^ c1 ^ k0;
    const std::uint32_t n2 = std::uint32_t(p0 >> 32) ^ c3 ^ k1;
    c1 = std::uint32_t(p1);
    c3 = std::uint32_t(p0);
    c0 = n0;
    c2 = n2;
  }
}

// The raw Philox block for one (seed, trial, stream, counter), through Random123 itself: the
// reference the tests hold the vectorised rounds against. The noise of step 4 g + j of period p
// is word j of counter (p << 32) | g.
inline r123::Philox4x32::ctr_type philox_block(std::uint64_t seed, std::uint32_t trial, Stream stream,
                                               std::uint64_t counter) {
  const r123::Philox4x32::ctr_type ctr = {{std::uint32_t(counter), std::uint32_t(counter >> 32),
                                           std::uint32_t(seed >> 32), std::uint32_t(stream)}};
  const r123::Philox4x32::key_type key = {{trial, std::uint32_t(seed)}};
  return r123::Philox4x32()(ctr, key);
}

#if defined(ESCAPADE_X86_DISPATCH)
// GCC 12 warns about its own intrinsics' undefined pass-through operands; nothing here is uninitialised.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// Philox4x32-10 on 16 lanes and `Chains` counters at once. The compiler turns the portable rounds'
// 32x32->64 products into 64-bit multiplies, three times slower than the even/odd vpmuludq pairs
// written here; independent chains hide the multiply latency of a round.
template <int Chains>
ESCAPADE_AVX512 inline void philox4x32_10_x16(__m512i (&c)[Chains][4], __m512i k0, __m512i k1) {
  const __m512i m0 = _mm512_set1_epi32(int(0xD2511F53u)), m1 = _mm512_set1_epi32(int(0xCD9E8D57u));
  const __m512i w0 = _mm512_set1_epi32(int(0x9E3779B9u)), w1 = _mm512_set1_epi32(int(0xBB67AE85u));
  constexpr __mmask16 odd = 0xAAAA;
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      k0 = _mm512_add_epi32(k0, w0);
      k1 = _mm512_add_epi32(k1, w1);
    }
    for (int j = 0; j < Chains; ++j) {
      const __m512i even0 = _mm512_mul_epu32(c[j][0], m0);
      const __m512i odd0 = _mm512_mul_epu32(_mm512_srli_epi64(c[j][0], 32), m0);
      const __m512i even1 = _mm512_mul_epu32(c[j][2], m1);
      const __m512i odd1 = _mm512_mul_epu32(_mm512_srli_epi64(c[j][2], 32), m1);
      const __m512i hi0 = _mm512_mask_blend_epi32(odd, _mm512_srli_epi64(even0, 32), odd0);
      const __m512i lo0 = _mm512_mask_blend_epi32(odd, even0, _mm512_slli_epi64(odd0, 32));
      const __m512i hi1 = _mm512_mask_blend_epi32(odd, _mm512_srli_epi64(even1, 32), odd1);
      const __m512i lo1 = _mm512_mask_blend_epi32(odd, even1, _mm512_slli_epi64(odd1, 32));
      c[j][0] = _mm512_ternarylogic_epi32(hi1, c[j][1], k0, 0x96);  // three-way xor
      c[j][2] = _mm512_ternarylogic_epi32(hi0, c[j][3], k1, 0x96);
      c[j][1] = lo1;
      c[j][3] = lo0;
    }
  }
}

// The AVX-512 words of Lanes (a multiple of 16) lanes, as philox_words gives them.
template <int Lanes, int Groups>
ESCAPADE_AVX512 inline void philox_words_avx512(std::uint32_t seed_lo, std::uint32_t seed_hi,
                                                 const std::uint32_t (&trial)[Lanes], const std::uint32_t (&period)[Lanes],
                                                 Stream stream, std::uint32_t first_group,
                                                 std::uint32_t (&words)[Groups][4][Lanes]) {
    for (int l = 0; l < Lanes; l += 16) {
      __m512i c[Groups][4];
      for (int g = 0; g < Groups; ++g) {
        c[g][0] = _mm512_set1_epi32(int(first_group + std::uint32_t(g)));
        c[g][1] = _mm512_loadu_si512(period + l);
        c[g][2] = _mm512_set1_epi32(int(seed_hi));
        c[g][3] = _mm512_set1_epi32(int(stream));
      }
      philox4x32_10_x16<Groups>(c, _mm512_loadu_si512(trial + l), _mm512_set1_epi32(int(seed_lo)));
      for (int g = 0; g < Groups; ++g)
        for (int k = 0; k < 4; ++k) _mm512_storeu_si512(words[g][k] + l, c[g][k]);
    }
}

// Whether this CPU runs AVX-512 (asked once).
inline bool cpu_has_avx512() {
#if defined(__AVX512F__)
  return true;
#else
  static const bool has = __builtin_cpu_supports("avx512f");
  return has;
#endif
}
#endif

// The four Philox words of `Groups` consecutive groups of each lane's period: words[group][k][lane].
template <int Lanes, int Groups>
inline void philox_words(std::uint64_t seed, const std::uint32_t (&trial)[Lanes], const std::uint32_t (&period)[Lanes],
                         Stream stream, std::uint32_t first_group, std::uint32_t (&words)[Groups][4][Lanes]) {
  const std::uint32_t seed_lo = std::uint32_t(seed), seed_hi = std::uint32_t(seed >> 32);
#if defined(ESCAPADE_X86_DISPATCH)
  if constexpr (Lanes % 16 == 0) {
    if (cpu_has_avx512()) {
      philox_words_avx512<Lanes, Groups>(seed_lo, seed_hi, trial, period, stream, first_group, words);
      return;
    }
  }
#endif
  for (int g = 0; g < Groups; ++g)
    for (int l = 0; l < Lanes; ++l) {
      std::uint32_t w0 = first_group + std::uint32_t(g), w1 = period[l], w2 = seed_hi, w3 = std::uint32_t(stream);
      philox4x32_10(w0, w1, w2, w3, trial[l], seed_lo);
      words[g][0][l] = w0;
      words[g][1][l] = w1;
      words[g][2][l] = w2;
      words[g][3][l] = w3;
    }
}

// Normals for `Lanes` trials at once, for steps 4*first_group .. 4*(first_group+groups)-1 of each
// lane's period, written step-major: out[step_offset * Lanes + lane]. Every lane runs the same
// instructions, so a lane's draws do not depend on its neighbours or on where the block starts.
template <int Lanes>
inline void fill_normals(std::uint64_t seed, const std::uint32_t (&trial)[Lanes], const std::uint32_t (&period)[Lanes],
                         Stream stream, std::uint32_t first_group, int groups, double* __restrict out) {
  constexpr int chains = 2;
  alignas(64) std::uint32_t words[chains][4][Lanes];
  for (int g = 0; g < groups; g += chains) {
    philox_words<Lanes, chains>(seed, trial, period, stream, first_group + std::uint32_t(g), words);
    for (int j = 0; j < chains && g + j < groups; ++j) {
      double* __restrict block = out + std::size_t(g + j) * 4 * Lanes;
#pragma omp simd
      for (int l = 0; l < Lanes; ++l) {
        float z0, z1, z2, z3;
        detail::box_muller(words[j][0][l], words[j][1][l], z0, z1);
        detail::box_muller(words[j][2][l], words[j][3][l], z2, z3);
        block[0 * Lanes + l] = z0;
        block[1 * Lanes + l] = z1;
        block[2 * Lanes + l] = z2;
        block[3 * Lanes + l] = z3;
      }
    }
  }
}

// The normals of one trial for its steps first_step .. first_step+count-1, counted from its start
// on a grid of steps_per_period: the same kernel with the trial in every lane, so a replayed draw
// equals the ensemble's bit for bit.
inline void normals_for_trial(std::uint64_t seed, std::uint32_t trial, Stream stream, std::uint64_t steps_per_period,
                              std::uint64_t first_step, std::size_t count, double* out) {
  constexpr int lanes = noise_lanes;
  std::uint32_t trials[lanes], periods[lanes];
  for (auto& t : trials) t = trial;
  double block[4 * lanes];
  for (std::size_t i = 0; i < count;) {
    const std::uint64_t step = first_step + i, k = step % steps_per_period;
    for (auto& p : periods) p = std::uint32_t(step / steps_per_period);
    fill_normals<lanes>(seed, trials, periods, stream, std::uint32_t(k / 4), 1, block);
    for (std::uint64_t j = k % 4; j < 4 && k - k % 4 + j < steps_per_period && i < count; ++j) out[i++] = block[j * lanes];
  }
}

}  // namespace escapade

#if defined(ESCAPADE_X86_DISPATCH)
#pragma GCC diagnostic pop
#endif
