// The supernodal layout of SparseLdl (see sparse_ldl.h) and its numeric
// passes: left-looking supernodal LDL^T (Ng & Peyton, SIAM J. Sci. Comput.
// 14(5), 1993; Davis, "Direct Methods for Sparse Linear Systems", SIAM 2006,
// sec. 9.1) with relaxed supernodes (Ashcraft & Grimes, ACM TOMS 15(4),
// 1989), without pivoting; for a split matrix, region by region (the two
// groups concurrently, then the top: see sparse_ldl.h).
//
// Why a supernode may be any chain j, j+1, ..., l of the elimination tree
// (parent(j) = j + 1): the pattern of column j of L, less its parent, lies in
// its parent's pattern (Liu, SIAM J. Matrix Anal. Appl. 11(1), 1990, thm
// 3.1), so the chain's columns all fit in the rows {j..l} plus column l's
// pattern below l.  The columns that do not fill that set hold explicit
// zeros, which cost a few multiply-adds by zero and change no number except
// the sign of a zero.
#include "sparse_ldl.h"

#include <algorithm>
#include <cstring>
#include <type_traits>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace motive::detail {

namespace {

// Relaxed amalgamation: a chain's next column joins the supernode if that
// adds no zero (a fundamental supernode), or if the supernode stays at most
// 16 columns wide with under 20 % of its slots (diagonal block's lower
// triangle and the rows below) explicit zeros.  Wider supernodes give longer
// contiguous loops, zeros cost multiply-adds; on the HMMWV's and the UAZ
// SAE's KKT matrices (250 and 387 rows) this factorized 7 % faster than
// fundamental supernodes alone and than CHOLMOD's looser defaults (Chen,
// Davis, Hager & Rajamanickam, ACM TOMS 35(3), 2008: up to 80 % zeros at 16
// columns), which nearly doubled the multiply-adds of these small matrices.
constexpr int kMaxRelaxedWidth = 16;
constexpr double kMaxZeroFraction = 0.2;

bool worth_merging(int width, long zeros, long slots) {
  if (zeros == 0) return true;
  return width <= kMaxRelaxedWidth && static_cast<double>(zeros) < kMaxZeroFraction * static_cast<double>(slots);
}

// f(g) for each group, on the team when there is one.
template <class F>
void each_group(ThreadTeam* team, F&& f) {
  if (team) {
    team->run(SparseLdl::kGroups, f);
  } else {
    for (int g = 0; g < SparseLdl::kGroups; ++g) f(g);
  }
}

// Two doubles in one SSE2 register (GCC's and Clang's vector extension);
// loads and stores through memcpy, as the panels are not 16-byte aligned.
using Pair = double __attribute__((vector_size(16)));
inline Pair load_pair(const double* p) {
  Pair v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store_pair(double* p, Pair v) { std::memcpy(p, &v, sizeof v); }

// The dense kernels below take their inner dimension kn as a template
// argument KN when it is small (a body's 6 columns, a joint's 5 rows: the
// common source widths), so the loop over k unrolls and the broadcast
// coefficients stay in registers across the rows; KN = 0 is the general
// loop.  Either way each sum runs over k ascending from zero: the same
// numbers.
constexpr int kMaxUnrolled = 8;

template <int KN>
struct Coefficients {
  // b[k ldb] broadcast, for KN > 0 loaded once
  Pair held[KN > 0 ? KN : 1];
  const double* b;
  int ldb;
  Coefficients(const double* b_, int ldb_) : b(b_), ldb(ldb_) {
    if constexpr (KN > 0)
      for (int k = 0; k < KN; ++k) held[k] = Pair{b[k * ldb], b[k * ldb]};
  }
  Pair operator[](int k) const {
    if constexpr (KN > 0) return held[k];
    else return Pair{b[k * ldb], b[k * ldb]};
  }
};

// out[r] = sum over k < kn of a[r + k lda] b[k ldb], r < len rounded up to a
// multiple of 2: a dense block times a vector.  The sum over k runs in
// registers, four rows at a time, the last one or two rows as two; the row
// past len reads whatever follows in the panel storage (padded at its end)
// and its sum is dropped.  Every row sums in the same order.
template <int KN>
void block_times_vector_n(const double* a, int lda, const double* b, int ldb, int kn, int len, double* out) {
  const int n = KN > 0 ? KN : kn;
  const Coefficients<KN> bk(b, ldb);
  int r = 0;
  for (; r + 2 < len; r += 4) {
    Pair s0 = {0.0, 0.0}, s1 = {0.0, 0.0};
    const double* ar = a + r;
    for (int k = 0; k < n; ++k) {
      s0 += load_pair(ar + k * lda) * bk[k];
      s1 += load_pair(ar + k * lda + 2) * bk[k];
    }
    store_pair(out + r, s0);
    store_pair(out + r + 2, s1);
  }
  if (r < len) {
    Pair s0 = {0.0, 0.0};
    const double* ar = a + r;
    for (int k = 0; k < n; ++k) s0 += load_pair(ar + k * lda) * bk[k];
    store_pair(out + r, s0);
  }
}

// y[r] -= sum over k < kn of a[r + k lda] b[k ldb] for r < len exactly (the
// panel's own columns: rows past len are another column's); as
// block_times_vector, the last partial block through a copy
template <int KN>
void subtract_block_times_vector_n(const double* a, int lda, const double* b, int ldb, int kn, int len, double* y) {
  const int n = KN > 0 ? KN : kn;
  const Coefficients<KN> bk(b, ldb);
  int r = 0;
  for (; r + 4 <= len; r += 4) {
    Pair s0 = {0.0, 0.0}, s1 = {0.0, 0.0};
    const double* ar = a + r;
    for (int k = 0; k < n; ++k) {
      s0 += load_pair(ar + k * lda) * bk[k];
      s1 += load_pair(ar + k * lda + 2) * bk[k];
    }
    store_pair(y + r, load_pair(y + r) - s0);
    store_pair(y + r + 2, load_pair(y + r + 2) - s1);
  }
  if (r < len) {
    double tail[4];
    block_times_vector_n<KN>(a + r, lda, b, ldb, kn, len - r, tail);
    for (int i = 0; r + i < len; ++i) y[r + i] -= tail[i];
  }
}

// The same for two coefficient vectors at once (two target columns), each
// row of a loaded once for both; out_b and out_c hold len rounded up to 2.
template <int KN>
void block_times_two_vectors_n(const double* a, int lda, const double* b, const double* c, int ldb, int kn, int len,
                               double* out_b, double* out_c) {
  const int n = KN > 0 ? KN : kn;
  const Coefficients<KN> bk(b, ldb), ck(c, ldb);
  int r = 0;
  for (; r + 2 < len; r += 4) {
    Pair s0 = {0.0, 0.0}, s1 = {0.0, 0.0}, t0 = {0.0, 0.0}, t1 = {0.0, 0.0};
    const double* ar = a + r;
    for (int k = 0; k < n; ++k) {
      const Pair a0 = load_pair(ar + k * lda), a1 = load_pair(ar + k * lda + 2);
      s0 += a0 * bk[k];
      s1 += a1 * bk[k];
      t0 += a0 * ck[k];
      t1 += a1 * ck[k];
    }
    store_pair(out_b + r, s0);
    store_pair(out_b + r + 2, s1);
    store_pair(out_c + r, t0);
    store_pair(out_c + r + 2, t1);
  }
  if (r < len) {
    // the last one or two rows: two
    Pair s0 = {0.0, 0.0}, t0 = {0.0, 0.0};
    const double* ar = a + r;
    for (int k = 0; k < n; ++k) {
      const Pair a0 = load_pair(ar + k * lda);
      s0 += a0 * bk[k];
      t0 += a0 * ck[k];
    }
    store_pair(out_b + r, s0);
    store_pair(out_c + r, t0);
  }
}

// f<KN>(args...) with KN = kn when 1 <= kn <= kMaxUnrolled, else f<0>
#define MOTIVE_DISPATCH_KN(f, kn, ...)            \
  switch (kn) {                                  \
    case 1: return f<1>(__VA_ARGS__);            \
    case 2: return f<2>(__VA_ARGS__);            \
    case 3: return f<3>(__VA_ARGS__);            \
    case 4: return f<4>(__VA_ARGS__);            \
    case 5: return f<5>(__VA_ARGS__);            \
    case 6: return f<6>(__VA_ARGS__);            \
    case 7: return f<7>(__VA_ARGS__);            \
    case 8: return f<8>(__VA_ARGS__);            \
    default: return f<0>(__VA_ARGS__);           \
  }
static_assert(kMaxUnrolled == 8, "MOTIVE_DISPATCH_KN lists the unrolled widths");

void block_times_vector(const double* a, int lda, const double* b, int ldb, int kn, int len, double* out) {
  MOTIVE_DISPATCH_KN(block_times_vector_n, kn, a, lda, b, ldb, kn, len, out)
}
void subtract_block_times_vector(const double* a, int lda, const double* b, int ldb, int kn, int len, double* y) {
  MOTIVE_DISPATCH_KN(subtract_block_times_vector_n, kn, a, lda, b, ldb, kn, len, y)
}
void block_times_two_vectors(const double* a, int lda, const double* b, const double* c, int ldb, int kn, int len,
                             double* out_b, double* out_c) {
  MOTIVE_DISPATCH_KN(block_times_two_vectors_n, kn, a, lda, b, c, ldb, kn, len, out_b, out_c)
}
#undef MOTIVE_DISPATCH_KN

// The solves keep their unknowns interleaved by right-hand side, x[xi R + q]
// (xw_), so that with two right-hand sides each operation on an unknown is
// one SSE2 operation on both: a lane is a Pair for R = 2, a double for R = 1.
// Each lane's arithmetic is that of the scalar loops, in their order.
template <int R>
using Lane = std::conditional_t<R == 2, Pair, double>;
template <int R>
inline Lane<R> load_lane(const double* p) {
  if constexpr (R == 2) return load_pair(p);
  else return *p;
}
template <int R>
inline void store_lane(double* p, Lane<R> v) {
  if constexpr (R == 2) store_pair(p, v);
  else *p = v;
}
template <int R>
inline Lane<R> splat(double a) {
  if constexpr (R == 2) return Pair{a, a};
  else return a;
}

// out[r R + q] = sum over k < kn of a[r + k lda] x[k R + q], r < len rounded
// up to a multiple of 2 (the rows below a supernode's diagonal block times
// its unknowns; out holds 2 (len + 1) lanes)
template <int R>
void block_times_lanes(const double* a, int lda, const double* x, int kn, int len, double* out) {
  for (int r = 0; r < len; r += 2) {
    Lane<R> s0 = splat<R>(0.0), s1 = splat<R>(0.0);
    const double* ar = a + r;
    for (int k = 0; k < kn; ++k) {
      const Lane<R> xk = load_lane<R>(x + k * R);
      s0 += splat<R>(ar[0]) * xk;
      s1 += splat<R>(ar[1]) * xk;
      ar += lda;
    }
    store_lane<R>(out + r * R, s0);
    store_lane<R>(out + (r + 1) * R, s1);
  }
}

// sum over r < len of a[r] g[r R + q], the even rows and the odd rows summed
// apart, then together, then the last odd one
template <int R>
Lane<R> dot_lanes(const double* a, const double* g, int len) {
  Lane<R> even = splat<R>(0.0), odd = splat<R>(0.0);
  int r = 0;
  for (; r + 2 <= len; r += 2) {
    even += splat<R>(a[r]) * load_lane<R>(g + r * R);
    odd += splat<R>(a[r + 1]) * load_lane<R>(g + (r + 1) * R);
  }
  Lane<R> v = even + odd;
  if (r < len) v += splat<R>(a[r]) * load_lane<R>(g + r * R);
  return v;
}

// the same for two right-hand sides gathered apart, g0[r] and g1[r]: a pair
// of rows of a loaded once for both (the even and odd rows are a Pair's
// lanes: the same sums)
inline Pair dot_two(const double* a, const double* g0, const double* g1, int len) {
  Pair s0 = {0.0, 0.0}, s1 = {0.0, 0.0};
  int r = 0;
  for (; r + 2 <= len; r += 2) {
    const Pair ar = load_pair(a + r);
    s0 += ar * load_pair(g0 + r);
    s1 += ar * load_pair(g1 + r);
  }
  Pair v = {s0[0] + s0[1], s1[0] + s1[1]};
  if (r < len) v += Pair{a[r], a[r]} * Pair{g0[r], g1[r]};
  return v;
}

}  // namespace

void SparseLdl::build_supernodes(const std::vector<int>& parent, const std::vector<int>& col_count,
                                 const std::vector<int>& new_of, std::span<const int> col_ptr,
                                 std::span<const int> row_idx) {
  const int n = n_;
  const bool split = split_.on;
  constexpr int kTop = kGroups;
  region_[0] = 0;
  region_[1] = split ? static_cast<int>(split_.rows[0].size()) : 0;
  region_[2] = split ? region_[1] + static_cast<int>(split_.rows[1].size()) : 0;
  region_[3] = n;
  auto region_of = [&](int j) { return j >= region_[2] ? 2 : j >= region_[1] ? 1 : 0; };
  const int top_count = n - region_[kTop];

  // partition into chains of the elimination tree, relaxed, none spanning
  // two regions
  sn_col_.assign(1, 0);
  {
    std::vector<int> mark(n, -1);
    // whether columns first .. j-1 fit in the rows {first..j} plus column j's
    // pattern: always for a chain (parent(j-1) = j), and for siblings of one
    // pattern (a joint's rows), whose block then holds explicit zeros
    auto fits = [&](int first, int j) {
      if (parent[j - 1] == j) return true;
      for (int p = l_col_ptr_[j]; p < l_col_ptr_[j + 1]; ++p) mark[l_row_[p]] = j;
      for (int c = first; c < j; ++c)
        for (int p = l_col_ptr_[c]; p < l_col_ptr_[c + 1]; ++p)
          if (l_row_[p] > j && mark[l_row_[p]] != j) return false;
      return true;
    };
    int first = 0;
    for (int j = 1; j <= n; ++j) {
      bool merge = false;
      if (j < n && region_of(j) == region_of(j - 1) && fits(first, j)) {
        // candidate supernode first .. j: column i holds (j - i) rows of the
        // diagonal block below its diagonal and column j's count below j
        long zeros = 0, slots = 0;
        for (int i = first; i <= j; ++i) {
          const long rows_below = (j - i) + col_count[j];
          slots += rows_below + 1;
          zeros += rows_below - col_count[i];
        }
        merge = worth_merging(j - first + 1, zeros, slots);
      }
      if (!merge) {
        sn_col_.push_back(j);
        first = j;
      }
    }
  }
  const int ns = static_cast<int>(sn_col_.size()) - 1;
  std::vector<int> sn_of(n);
  for (int s = 0; s < ns; ++s)
    for (int j = sn_col_[s]; j < sn_col_[s + 1]; ++j) sn_of[j] = s;
  for (int g = 0; g <= kRegions; ++g) {
    sn_region_[g] = ns;
    for (int s = 0; s < ns; ++s)
      if (sn_col_[s] >= region_[g]) {
        sn_region_[g] = s;
        break;
      }
  }
  sn_region_[kRegions] = ns;

  // rows of each supernode (its columns, then its last column's pattern)
  // and its panel, each region's panels kPad slots after the previous one's
  sn_row_ptr_.assign(1, 0);
  sn_row_.clear();
  sn_val_ptr_.assign(ns, 0);
  sn_max_rows_ = 0;
  long slots = 0;
  for (int g = 0; g < kRegions; ++g) {
    if (split && g > 0) slots += kPad;
    val_region_[g] = static_cast<int>(slots);
    for (int s = sn_region_[g]; s < sn_region_[g + 1]; ++s) {
      const int f = sn_col_[s], l = sn_col_[s + 1] - 1;
      for (int j = f; j <= l; ++j) sn_row_.push_back(j);
      sn_row_.insert(sn_row_.end(), l_row_.begin() + l_col_ptr_[l], l_row_.begin() + l_col_ptr_[l + 1]);
      sn_row_ptr_.push_back(static_cast<int>(sn_row_.size()));
      const int m = sn_row_ptr_[s + 1] - sn_row_ptr_[s], w = l - f + 1;
      sn_val_ptr_[s] = static_cast<int>(slots);
      slots += static_cast<long>(m) * w;
      if (slots > std::numeric_limits<int>::max() / 2 - 4 * kPad)
        throw std::invalid_argument("SparseLdl::analyze: the supernodal factor exceeds INT_MAX / 2 slots");
      sn_max_rows_ = std::max(sn_max_rows_, m);
    }
  }
  val_region_[kRegions] = static_cast<int>(slots);

  // where the solves keep each unknown (xi)
  for (int g = 0; g < kRegions; ++g) x_region_[g] = split ? g * kPad : 0;
  for (int g = 0; g < kGroups; ++g) x_part_[g] = n + kRegions * kPad + g * (top_count + kPad);
  sn_xi_.assign(ns, 0);
  sn_row_fwd_.assign(sn_row_.size(), 0);
  sn_row_bwd_.assign(sn_row_.size(), 0);
  for (int s = 0; s < ns; ++s) {
    const int g = region_of(sn_col_[s]);
    sn_xi_[s] = sn_col_[s] + x_region_[g];
    for (int p = sn_row_ptr_[s]; p < sn_row_ptr_[s + 1]; ++p) {
      const int j = sn_row_[p], rj = region_of(j);
      if (split && rj != g && rj != kTop)
        throw std::logic_error("SparseLdl: a group's supernode reaches the other group");
      sn_row_bwd_[p] = j + x_region_[rj];
      sn_row_fwd_[p] = (split && g < kTop && rj == kTop) ? x_part_[g] + (j - region_[kTop]) : sn_row_bwd_[p];
    }
  }

  // position of row i in supernode s's rows (they ascend)
  auto row_pos = [&](int s, int i) {
    const auto first = sn_row_.begin() + sn_row_ptr_[s], last = sn_row_.begin() + sn_row_ptr_[s + 1];
    return static_cast<int>(std::lower_bound(first, last, i) - first);
  };
  // A's upper entry (i, k) is L's lower (max, min) in the new numbering:
  // column min's supernode, its panel's slot of that row
  layout_slot_.assign(row_idx.size(), 0);
  for (int k = 0; k < n; ++k) {
    for (int p = col_ptr[k]; p < col_ptr[k + 1]; ++p) {
      const int a = new_of[row_idx[p]], b = new_of[k];
      const int c = std::min(a, b), r = std::max(a, b), s = sn_of[c];
      const int m = sn_row_ptr_[s + 1] - sn_row_ptr_[s];
      layout_slot_[p] = sn_val_ptr_[s] + (c - sn_col_[s]) * m + row_pos(s, r);
    }
  }

  // updates: supernode d's rows below its columns, in runs falling within
  // one target's columns; each update maps d's rows from the run on to the
  // target's rows (a subset, by the etree property above)
  std::vector<std::vector<Update>> into(ns);
  upd_map_.clear();
  for (int d = 0; d < ns; ++d) {
    const int r0 = sn_row_ptr_[d], m = sn_row_ptr_[d + 1] - r0, w = sn_col_[d + 1] - sn_col_[d];
    for (int i = w; i < m;) {
      const int t = sn_of[sn_row_[r0 + i]];
      int last = i;
      while (last < m && sn_row_[r0 + last] < sn_col_[t + 1]) ++last;
      const int map = static_cast<int>(upd_map_.size());
      const int t0 = sn_row_ptr_[t], tm = sn_row_ptr_[t + 1] - t0;
      int q = 0;
      for (int r = i; r < m; ++r) {
        while (q < tm && sn_row_[t0 + q] < sn_row_[r0 + r]) ++q;
        if (q == tm || sn_row_[t0 + q] != sn_row_[r0 + r])
          throw std::logic_error("SparseLdl: a supernode's rows are not in its ancestor's");
        upd_map_.push_back(q);
      }
      bool contiguous = true;
      for (int r = i; r < m; ++r) contiguous &= upd_map_[map + r - i] == upd_map_[map] + (r - i);
      into[t].push_back(Update{d, i, last, map, contiguous});
      i = last;
    }
  }
  upd_ptr_.assign(1, 0);
  upd_cut_.assign(static_cast<std::size_t>(ns) * (kRegions + 1), 0);
  upd_.clear();
  for (int t = 0; t < ns; ++t) {
    // sources ascend, so they come region by region
    int* const cut = upd_cut_.data() + static_cast<std::size_t>(t) * (kRegions + 1);
    for (int g = 0; g <= kRegions; ++g) {
      cut[g] = static_cast<int>(upd_.size());
      for (const Update& u : into[t])
        if (g < kRegions && region_of(sn_col_[u.src]) < g) ++cut[g];
    }
    upd_.insert(upd_.end(), into[t].begin(), into[t].end());
    upd_ptr_.push_back(static_cast<int>(upd_.size()));
    cut[kRegions] = upd_ptr_[t + 1];
  }

  // L and L D, in panels of the same layout; the padding covers the
  // kernels' reads past a panel's end
  sn_val_.assign(static_cast<std::size_t>(slots) + kPad, 0.0);
  ld_val_.assign(static_cast<std::size_t>(slots) + kPad, 0.0);
  layout_scratch_.assign(sn_val_.size(), 0.0);
  d_inv_.assign(static_cast<std::size_t>(n) + kRegions * kPad, 0.0);
  xw_.assign(2 * static_cast<std::size_t>(split ? x_part_[kGroups - 1] + top_count + kPad : n + kPad), 0.0);
  // each region's scratch (two columns' updates, or the rows below a
  // supernode for each of two right-hand sides) and, for a group, its
  // updates of the top's panels, kPad doubles from any other's
  const int scratch = sn_max_rows_ + 8;
  const int top_slots = val_region_[kRegions] - val_region_[kTop];
  for (int g = 0; g < kRegions; ++g) {
    Worker& wk = worker_[g];
    const bool buf = split && g < kTop;
    wk.mem.assign(static_cast<std::size_t>(2 * kPad + 2 * scratch + (buf ? top_slots + 8 : 0)), 0.0);
    wk.acc = wk.mem.data() + kPad;
    wk.acc2 = wk.acc + scratch;
    wk.top_buf = buf ? wk.acc2 + scratch : nullptr;
  }
}

// L(t-rows, t-cols) -= L(t-rows, d) D_d L(t-cols, d)^T for the update's
// source d, into the target panel (m rows)
void SparseLdl::apply_update(const Update& up, double* target_panel, int m, double* acc, double* acc2) const {
  const int sw = sn_col_[up.src + 1] - sn_col_[up.src];
  const int sm = sn_row_ptr_[up.src + 1] - sn_row_ptr_[up.src];
  const double* const src = sn_val_.data() + sn_val_ptr_[up.src];
  const double* const ld_src = ld_val_.data() + sn_val_ptr_[up.src];
  // target column = source row i (a target row within its columns is its
  // column); rows from i down (the lower part), two target columns at a
  // time when there are two (the second's row i, above its diagonal, lands
  // in the panel's unused upper part and is skipped)
  const int* const map0 = upd_map_.data() + up.map - up.first;
  if (sw == 1) {
    // a single source column (a joint's row, a shaft): scaled, no sum to form
    for (int i = up.first; i < up.last; ++i) {
      const int* const map = map0 + i;
      double* const target = target_panel + map[0] * m;
      const double t = ld_src[i];
      for (int r = 0; r < sm - i; ++r) target[map[r]] -= src[i + r] * t;
    }
    return;
  }
  for (int i = up.first; i < up.last; i += 2) {
    const int len = sm - i;
    const int* const map = map0 + i;
    double* const target = target_panel + map[0] * m;
    if (i + 1 < up.last) {
      block_times_two_vectors(src + i, sm, ld_src + i, ld_src + i + 1, sm, sw, len, acc, acc2);
      double* const target1 = target_panel + map[1] * m;
      if (up.contiguous) {
        // target rows map[0] + r: the same subtractions, two rows at a time
        double* const y = target + map[0];
        double* const z = target1 + map[0];
        y[0] -= acc[0];
        int r = 1;
        for (; r + 2 <= len; r += 2) {
          store_pair(y + r, load_pair(y + r) - load_pair(acc + r));
          store_pair(z + r, load_pair(z + r) - load_pair(acc2 + r));
        }
        if (r < len) {
          y[r] -= acc[r];
          z[r] -= acc2[r];
        }
        continue;
      }
      target[map[0]] -= acc[0];
      for (int r = 1; r < len; ++r) {
        target[map[r]] -= acc[r];
        target1[map[r]] -= acc2[r];
      }
    } else {
      block_times_vector(src + i, sm, ld_src + i, sm, sw, len, acc);
      for (int r = 0; r < len; ++r) target[map[r]] -= acc[r];
    }
  }
}

// One region's supernodes, column by column: its descendants' updates
// (left-looking, sources ascending), then the dense LDL^T of the panel.
// Each panel keeps L D beside L: a column of L D is the column before its
// division by D_cc, and it is what both kinds of update multiply by.  The
// top first adds the groups' updates of its panels (group 0's, then group
// 1's); a group ends with its updates of the top's panels, into its buffer.
void SparseLdl::factorize_region(int g, const double* layout_values) {
  constexpr int kTop = kGroups;
  Worker& wk = worker_[g];
  wk.bad = -1;
  double* const lx = sn_val_.data();
  double* const ldx = ld_val_.data();
  const bool add_groups = g == kTop && split_.on;
  double* const d_inv = d_inv_.data();
  double* const acc = wk.acc;
  double min_abs = std::numeric_limits<double>::infinity();
  // the region's panels: A's entries, zeros elsewhere (the layout), in one
  // copy unless they are there (factorize_layout); a supernode's panel is
  // only written while it is processed
  if (layout_values != lx)
    std::copy(layout_values + val_region_[g], layout_values + val_region_[g + 1], lx + val_region_[g]);
  for (int s = sn_region_[g]; s < sn_region_[g + 1]; ++s) {
    const int w = sn_col_[s + 1] - sn_col_[s], xf = sn_xi_[s];
    const int m = sn_row_ptr_[s + 1] - sn_row_ptr_[s];
    double* const panel = lx + sn_val_ptr_[s];
    double* const ld_panel = ldx + sn_val_ptr_[s];
    // then (top) the groups' updates
    if (add_groups) {
      for (int q = 0; q < kGroups; ++q) {
        const double* const buf = worker_[q].top_buf + (sn_val_ptr_[s] - val_region_[kTop]);
        for (int i = 0; i < m * w; ++i) panel[i] += buf[i];
      }
    }
    const int* const cut = upd_cut_.data() + static_cast<std::size_t>(s) * (kRegions + 1);
    for (int u = cut[g]; u < cut[g + 1]; ++u) apply_update(upd_[u], panel, m, acc, wk.acc2);

    // dense left-looking LDL^T of the panel; L_rc = y_r / D_cc as up-looking
    for (int c = 0; c < w; ++c) {
      double* const pc = panel + c * m;
      if (c > 0) {
        subtract_block_times_vector(panel + c, m, ld_panel + c, m, c, m - c, pc + c);
      }
      const double dc = pc[c];
      if (dc == 0.0 || !std::isfinite(dc)) {
        const int j = sn_col_[s] + c;
        wk.bad = order_.empty() ? j : order_[j];
        return;
      }
      const double inv = 1.0 / dc;
      d_inv[xf + c] = inv;
      min_abs = std::min(min_abs, std::abs(dc));
      // column c of L D is the column before its division; two rows at a time
      double* const ldc = ld_panel + c * m;
      const Pair inv2 = {inv, inv};
      int r = c;
      for (; r + 2 <= m; r += 2) {
        const Pair v = load_pair(pc + r);
        store_pair(ldc + r, v);
        store_pair(pc + r, v * inv2);
      }
      if (r < m) {
        ldc[r] = pc[r];
        pc[r] *= inv;
      }
    }
  }
  wk.min_abs = min_abs;
  if (g < kTop && split_.on) {
    const int first = val_region_[kTop];
    std::fill(wk.top_buf, wk.top_buf + (val_region_[kTop + 1] - first), 0.0);
    for (int t = sn_region_[kTop]; t < sn_region_[kTop + 1]; ++t) {
      const int m = sn_row_ptr_[t + 1] - sn_row_ptr_[t];
      const int* const cut = upd_cut_.data() + static_cast<std::size_t>(t) * (kRegions + 1);
      for (int u = cut[g]; u < cut[g + 1]; ++u)
        apply_update(upd_[u], wk.top_buf + (sn_val_ptr_[t] - first), m, acc, wk.acc2);
    }
  }
}

bool SparseLdl::factorize_supernodal(const double* values, ThreadTeam* team) {
  constexpr int kTop = kGroups;
  if (split_.on) {
    each_group(team, [&](int g) { factorize_region(g, values); });
    int bad = -1;
    for (int g = 0; g < kGroups; ++g)
      if (worker_[g].bad >= 0 && (bad < 0 || worker_[g].bad < bad)) bad = worker_[g].bad;
    if (bad >= 0) {
      bad_pivot_ = bad;
      return false;
    }
  }
  factorize_region(kTop, values);
  if (worker_[kTop].bad >= 0) {
    bad_pivot_ = worker_[kTop].bad;
    return false;
  }
  double min_abs = worker_[kTop].min_abs;
  if (split_.on)
    for (int g = 0; g < kGroups; ++g) min_abs = std::min(min_abs, worker_[g].min_abs);
  min_abs_pivot_ = n_ > 0 ? min_abs : 0.0;
  return true;
}

// L z = b over one region's supernodes (the diagonal block's triangle, then
// the rows below as one dense product scattered: a group's top rows into
// its partial sums), then D for the region's rows; x interleaved (xw_).
template <int R>
void SparseLdl::forward_region(int g, double* x, double* work) const {
  const double* const lx = sn_val_.data();
  for (int s = sn_region_[g]; s < sn_region_[g + 1]; ++s) {
    const int f = sn_xi_[s], w = sn_col_[s + 1] - sn_col_[s];
    const int r0 = sn_row_ptr_[s], m = sn_row_ptr_[s + 1] - r0, below = m - w;
    const double* const panel = lx + sn_val_ptr_[s];
    double* const xf = x + f * R;
    for (int c = 0; c < w; ++c) {
      const double* const pc = panel + c * m;
      const Lane<R> xc = load_lane<R>(xf + c * R);
      for (int r = c + 1; r < w; ++r) store_lane<R>(xf + r * R, load_lane<R>(xf + r * R) - splat<R>(pc[r]) * xc);
    }
    if (below == 0) continue;
    block_times_lanes<R>(panel + w, m, xf, w, below, work);
    const int* const ri = sn_row_fwd_.data() + r0 + w;
    for (int r = 0; r < below; ++r)
      store_lane<R>(x + ri[r] * R, load_lane<R>(x + ri[r] * R) - load_lane<R>(work + r * R));
  }
  const int x0 = region_[g] + x_region_[g], x1 = region_[g + 1] + x_region_[g];
  for (int j = x0; j < x1; ++j) store_lane<R>(x + j * R, load_lane<R>(x + j * R) * splat<R>(d_inv_[j]));
}

// L^T x = z over one region's supernodes, last first, the rows below each
// gathered once
template <int R>
void SparseLdl::backward_region(int g, double* x, double* work) const {
  const double* const lx = sn_val_.data();
  for (int s = sn_region_[g + 1] - 1; s >= sn_region_[g]; --s) {
    const int f = sn_xi_[s], w = sn_col_[s + 1] - sn_col_[s];
    const int r0 = sn_row_ptr_[s], m = sn_row_ptr_[s + 1] - r0, below = m - w;
    const double* const panel = lx + sn_val_ptr_[s];
    const int* const ri = sn_row_bwd_.data() + r0 + w;
    // the rows below, gathered (two right-hand sides apart: dot_two)
    double* const g1 = work + sn_max_rows_ + 8;
    if constexpr (R == 2) {
      for (int r = 0; r < below; ++r) {
        work[r] = x[2 * ri[r]];
        g1[r] = x[2 * ri[r] + 1];
      }
    } else {
      for (int r = 0; r < below; ++r) work[r] = x[ri[r]];
    }
    double* const xf = x + f * R;
    for (int c = w - 1; c >= 0; --c) {
      const double* const pc = panel + c * m;
      Lane<R> dot;
      if constexpr (R == 2) dot = dot_two(pc + w, work, g1, below);
      else dot = dot_lanes<R>(pc + w, work, below);
      Lane<R> xv = load_lane<R>(xf + c * R) - dot;
      for (int r = c + 1; r < w; ++r) xv -= splat<R>(pc[r]) * load_lane<R>(xf + r * R);
      store_lane<R>(xf + c * R, xv);
    }
  }
}

// Unsplit: copied in, both passes, copied out.  Split: the groups' forward
// passes concurrently (each copying its rows in), the top's rows gathered
// with the groups' partial sums (group 0's, then group 1's), the top's
// passes, then the groups' backward passes concurrently (each copying its
// rows out).  The scratch of each region's worker (acc, acc2: 2 (rows + 8)
// doubles) holds R lanes of a supernode's rows below.
template <int R>
void SparseLdl::solve_supernodal(double* const (&x)[R], ThreadTeam* team) {
  constexpr int kTop = kGroups;
  double* const xw = xw_.data();
  if (!split_.on) {
    for (int i = 0; i < n_; ++i)
      for (int q = 0; q < R; ++q) xw[i * R + q] = x[q][i];
    forward_region<R>(kTop, xw, worker_[kTop].acc);
    backward_region<R>(kTop, xw, worker_[kTop].acc);
    for (int i = 0; i < n_; ++i)
      for (int q = 0; q < R; ++q) x[q][i] = xw[i * R + q];
    return;
  }
  const int top_count = region_[kTop + 1] - region_[kTop];
  each_group(team, [&](int g) {
    std::fill(xw + x_part_[g] * R, xw + (x_part_[g] + top_count) * R, 0.0);
    for (int j = region_[g]; j < region_[g + 1]; ++j)
      for (int q = 0; q < R; ++q) xw[(j + x_region_[g]) * R + q] = x[q][order_[j]];
    forward_region<R>(g, xw, worker_[g].acc);
  });
  for (int t = 0; t < top_count; ++t) {
    const int j = region_[kTop] + t;
    for (int q = 0; q < R; ++q)
      xw[(j + x_region_[kTop]) * R + q] =
          x[q][order_[j]] + xw[(x_part_[0] + t) * R + q] + xw[(x_part_[1] + t) * R + q];
  }
  forward_region<R>(kTop, xw, worker_[kTop].acc);
  backward_region<R>(kTop, xw, worker_[kTop].acc);
  for (int j = region_[kTop]; j < region_[kTop + 1]; ++j)
    for (int q = 0; q < R; ++q) x[q][order_[j]] = xw[(j + x_region_[kTop]) * R + q];
  each_group(team, [&](int g) {
    backward_region<R>(g, xw, worker_[g].acc);
    for (int j = region_[g]; j < region_[g + 1]; ++j)
      for (int q = 0; q < R; ++q) x[q][order_[j]] = xw[(j + x_region_[g]) * R + q];
  });
}

template void SparseLdl::solve_supernodal<1>(double* const (&)[1], ThreadTeam*);
template void SparseLdl::solve_supernodal<2>(double* const (&)[2], ThreadTeam*);

}  // namespace motive::detail
