// The whole order of every row of an n x n table of keys, n <= 128: per row its columns sorted
// by key, high to low, ties to the lower column, as n bytes. Q-learning's greedy choice is the
// first column of its row's order that the episode has not visited, and up to 128 sites the
// visited set is two 64-bit words: with AVX-512 BITALG one instruction reads, for 64 places of
// the order at once, each place's column's bit of the set. RowLeaders walks its list column by
// column instead and moves a changed entry one place at a time; on 50 sites that walk and those
// moves took 40 % of the learner's instructions. A changed key's new place is counted with
// vector compares and the order moved by one byte permutation. Without AVX-512 (checked when
// the program runs), or on a processor or compiler without the x86 intrinsics (checked when it
// is built, or with -DROMIE_NO_SIMD: ROMIE_WHOLE_ROW_SIMD), loops give the same answers.
#pragma once

#if defined(__x86_64__) && defined(__has_include) && !defined(ROMIE_NO_SIMD)
#if __has_include(<immintrin.h>)
#include <immintrin.h>
#define ROMIE_WHOLE_ROW_SIMD 1
#endif
#endif

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace romie::planner {

class WholeRowOrder {
 public:
  static constexpr int kMaxColumns = 128;
  // a set of columns: bit c % 64 of word c / 64
  using Set = std::uint64_t[2];

  // every key equal: each row in column order
  explicit WholeRowOrder(int n)
      : n_(n), rows_(n),
        vector_(simd_supported()) {
    for (int h = 0; h < 2; ++h) {
      const int k = std::min(std::max(n - 64 * h, 0), 64);
      places_[h] = k == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << k) - 1;
    }
    for (auto& r : rows_)
      for (int c = 0; c < kMaxColumns; ++c) r.col[c] = std::uint8_t(c < n ? c : 0);
  }

  int column(int s, int r) const { return rows_[s].col[r]; }
  void prefetch(int s) const { __builtin_prefetch(rows_[s].col); }
  // whether the AVX-512 forms answer (else the loops do; the answers are the same)
  bool vectorised() const { return vector_; }
  // the loops from now on (tests compare the two)
  void use_loops() { vector_ = false; }

  // the first place in row s's order whose column is not in `closed`; -1 if every one is
  int first_open(int s, const Set& closed) const {
#ifdef ROMIE_WHOLE_ROW_SIMD
    if (vector_) return first_open_bitalg(rows_[s].col, closed);
#endif
    return first_open_loop(rows_[s].col, closed);
  }

  // column a of row s takes key k. Called before the key is written: row holds the row's n
  // keys in column order as they were when row s's order was last changed (a read of the row
  // right after that write would wait for the store to reach the cache)
  void changed(int s, int a, const float* row, float k) {
#ifdef ROMIE_WHOLE_ROW_SIMD
    if (vector_) return changed_vbmi(rows_[s].col, a, row, k);
#endif
    changed_loop(rows_[s].col, a, row, k);
  }

  // whether this build and this processor have the AVX-512 forms
  static bool simd_supported() {
#ifdef ROMIE_WHOLE_ROW_SIMD
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vbmi") &&
           __builtin_cpu_supports("avx512bitalg");
#else
    return false;
#endif
  }

 private:
  struct alignas(64) Row {
    std::uint8_t col[kMaxColumns];
  };

  [[gnu::noinline]] int first_open_loop(const std::uint8_t* col, const Set& closed) const {
    for (int r = 0; r < n_; ++r)
      if (!(closed[col[r] >> 6] >> (col[r] & 63) & 1)) return r;
    return -1;
  }
#ifdef ROMIE_WHOLE_ROW_SIMD
  // bit r of a shuffle is bit col[r] % 64 of the word broadcast to every lane (each byte of the
  // order picks a bit of its lane's 64-bit word); columns of 64 and up take the second word's
  __attribute__((target("avx512f,avx512bw,avx512bitalg,bmi"))) std::uint64_t shut(const std::uint8_t* col, int h,
                                                                                  const Set& closed) const {
    const __m512i order = _mm512_load_si512(col + 64 * h);
    const std::uint64_t low = _mm512_bitshuffle_epi64_mask(_mm512_set1_epi64(std::int64_t(closed[0])), order);
    if (n_ <= 64) return low;
    const std::uint64_t high = _mm512_bitshuffle_epi64_mask(_mm512_set1_epi64(std::int64_t(closed[1])), order);
    const std::uint64_t upper = _mm512_test_epi8_mask(order, _mm512_set1_epi8(64));
    return (low & ~upper) | (high & upper);
  }
  __attribute__((target("avx512f,avx512bw,avx512bitalg,bmi"))) int first_open_bitalg(const std::uint8_t* col,
                                                                                     const Set& closed) const {
    if (const std::uint64_t open = ~shut(col, 0, closed) & places_[0]) return int(_tzcnt_u64(open));
    if (n_ <= 64) return -1;
    const std::uint64_t open = ~shut(col, 1, closed) & places_[1];
    return open ? 64 + int(_tzcnt_u64(open)) : -1;
  }

#endif

  // a's place once its key is k: the other columns of higher key, and of equal key and lower index
  int new_place_loop(int a, const float* row, float k) const {
    int q = 0;
    for (int c = 0; c < n_; ++c) q += c != a && (row[c] > k || (row[c] == k && c < a));
    return q;
  }
  [[gnu::noinline]] void changed_loop(std::uint8_t* col, int a, const float* row, float k) const {
    const int q = new_place_loop(a, row, k);
    int p = 0;
    while (col[p] != a) ++p;
    if (p < q) std::memmove(col + p, col + p + 1, size_t(q - p));
    if (q < p) std::memmove(col + q + 1, col + q, size_t(p - q));
    col[q] = std::uint8_t(a);
  }
  // bits [lo, hi) of the 64 places from 64 h
  static std::uint64_t span(int lo, int hi, int h) {
    lo = std::min(std::max(lo - 64 * h, 0), 64), hi = std::min(std::max(hi - 64 * h, 0), 64);
    const auto below = [](int k) { return k == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << k) - 1; };
    return below(hi) & ~below(lo);
  }
#ifdef ROMIE_WHOLE_ROW_SIMD
  // the same from a compare per 16 keys and a byte permutation per 64 places of the order
  __attribute__((target("avx512f,avx512bw,avx512vbmi,bmi,bmi2,popcnt"))) void changed_vbmi(std::uint8_t* col, int a,
                                                                                      const float* row,
                                                                                      float key) const {
    const __m512 k = _mm512_set1_ps(key);
    // per 64 columns: the bits of higher keys and of equal keys, then those of the columns
    // before a among the equal ones
    int q = -(row[a] > key);  // a's old key is counted below if it is higher
    for (int h = 0; h * 64 < n_; ++h) {
      std::uint64_t gt = 0, eq = 0;
      for (int j = 0; j < 64 && h * 64 + j < n_; j += 16) {
        const int left = n_ - h * 64 - j;
        const __mmask16 in = left >= 16 ? __mmask16(0xFFFF) : __mmask16(_bzhi_u32(0xFFFF, unsigned(left)));
        const __m512 v = _mm512_maskz_loadu_ps(in, row + h * 64 + j);  // masked lanes are not read
        gt |= std::uint64_t(_mm512_mask_cmp_ps_mask(in, v, k, _CMP_GT_OQ)) << j;
        eq |= std::uint64_t(_mm512_mask_cmp_ps_mask(in, v, k, _CMP_EQ_OQ)) << j;
      }
      q += int(_mm_popcnt_u64(gt) + _mm_popcnt_u64(eq & span(0, a, h)));
    }
    const int halves = n_ <= 64 ? 1 : 2;
    __m512i order[2] = {_mm512_load_si512(col), halves > 1 ? _mm512_load_si512(col + 64) : _mm512_setzero_si512()};
    const __m512i target = _mm512_set1_epi8(char(a));
    const std::uint64_t at0 = _mm512_cmpeq_epi8_mask(order[0], target);
    const int p = at0 ? int(_tzcnt_u64(at0)) : 64 + int(_tzcnt_u64(_mm512_cmpeq_epi8_mask(order[1], target)));
    if (p == q) return;
    // place i takes the column of place src(i): a's old place p for i = q, its neighbour for the
    // places between, itself elsewhere
    const int lo = p < q ? p : q + 1, hi = p < q ? q : p + 1;  // the places that shift: [lo, hi)
    __m512i next[2];
    for (int h = 0; h < halves; ++h) {
      const __m512i iota = _mm512_loadu_si512(kIota.data() + 64 * h);
      __m512i src = p < q ? _mm512_mask_add_epi8(iota, span(lo, hi, h), iota, _mm512_set1_epi8(1))
                          : _mm512_mask_sub_epi8(iota, span(lo, hi, h), iota, _mm512_set1_epi8(1));
      src = _mm512_mask_mov_epi8(src, span(q, q + 1, h), _mm512_set1_epi8(char(p)));
      // places 64-127 of the order are the second vector's: a two-table permutation
      next[h] = _mm512_permutex2var_epi8(order[0], src, order[1]);
    }
    for (int h = 0; h < halves; ++h) _mm512_store_si512(col + 64 * h, next[h]);
  }
#endif
  static constexpr std::array<std::uint8_t, kMaxColumns> kIota = [] {
    std::array<std::uint8_t, kMaxColumns> places{};
    for (int i = 0; i < kMaxColumns; ++i) places[i] = std::uint8_t(i);
    return places;
  }();

  int n_;
  std::uint64_t places_[2];  // a bit for each place of the order
  std::vector<Row> rows_;
  bool vector_;
};

}  // namespace romie::planner
