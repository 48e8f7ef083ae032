// The supernodal layout of SparseLdl (see sparse_ldl.h) and its numeric
// passes: left-looking supernodal LDL^T (Ng & Peyton, SIAM J. Sci. Comput.
// 14(5), 1993; Davis, "Direct Methods for Sparse Linear Systems", SIAM 2006,
// sec. 9.1) with relaxed supernodes (Ashcraft & Grimes, ACM TOMS 15(4),
// 1989), without pivoting, as the up-looking pass it replaces.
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

}  // namespace

void SparseLdl::build_supernodes(const std::vector<int>& parent, const std::vector<int>& col_count) {
  const int n = n_;
  // partition into chains of the elimination tree, relaxed
  sn_col_.assign(1, 0);
  {
    int first = 0;
    for (int j = 1; j <= n; ++j) {
      bool merge = false;
      if (j < n && parent[j - 1] == j) {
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

  // rows of each supernode: its columns, then its last column's pattern
  sn_row_ptr_.assign(1, 0);
  sn_row_.clear();
  sn_val_ptr_.assign(1, 0);
  sn_max_rows_ = sn_max_cols_ = 0;
  long slots = 0;
  for (int s = 0; s < ns; ++s) {
    const int f = sn_col_[s], l = sn_col_[s + 1] - 1;
    for (int j = f; j <= l; ++j) sn_row_.push_back(j);
    sn_row_.insert(sn_row_.end(), l_row_.begin() + l_col_ptr_[l], l_row_.begin() + l_col_ptr_[l + 1]);
    sn_row_ptr_.push_back(static_cast<int>(sn_row_.size()));
    const int m = sn_row_ptr_[s + 1] - sn_row_ptr_[s], w = l - f + 1;
    slots += static_cast<long>(m) * w;
    if (slots > std::numeric_limits<int>::max())
      throw std::invalid_argument("SparseLdl::analyze: the supernodal factor exceeds INT_MAX slots");
    sn_val_ptr_.push_back(static_cast<int>(slots));
    sn_max_rows_ = std::max(sn_max_rows_, m);
    sn_max_cols_ = std::max(sn_max_cols_, w);
  }

  // position of row i in supernode s's rows (they ascend)
  auto row_pos = [&](int s, int i) {
    const auto first = sn_row_.begin() + sn_row_ptr_[s], last = sn_row_.begin() + sn_row_ptr_[s + 1];
    return static_cast<int>(std::lower_bound(first, last, i) - first);
  };
  // A's upper entry (i, k), i <= k, is L's lower (k, i): column i's supernode
  a_dst_.resize(a_row_.size());
  for (int k = 0; k < n; ++k) {
    for (int p = a_col_ptr_[k]; p < a_col_ptr_[k + 1]; ++p) {
      const int i = a_row_[p], s = sn_of[i];
      const int m = sn_row_ptr_[s + 1] - sn_row_ptr_[s];
      a_dst_[p] = sn_val_ptr_[s] + (i - sn_col_[s]) * m + row_pos(s, k);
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
      into[t].push_back(Update{d, i, last, static_cast<int>(upd_map_.size())});
      const int t0 = sn_row_ptr_[t], tm = sn_row_ptr_[t + 1] - t0;
      int q = 0;
      for (int r = i; r < m; ++r) {
        while (q < tm && sn_row_[t0 + q] < sn_row_[r0 + r]) ++q;
        if (q == tm || sn_row_[t0 + q] != sn_row_[r0 + r])
          throw std::logic_error("SparseLdl: a supernode's rows are not in its ancestor's");
        upd_map_.push_back(q);
      }
      i = last;
    }
  }
  upd_ptr_.assign(1, 0);
  upd_.clear();
  for (int t = 0; t < ns; ++t) {
    upd_.insert(upd_.end(), into[t].begin(), into[t].end());
    upd_ptr_.push_back(static_cast<int>(upd_.size()));
  }

  // L D twice per entry, row-major in each panel: (r, k) at
  // 2 (sn_val_ptr_[s] + r w + k), so a row of it is a ready vector of
  // coefficients; the padding covers the kernels' reads past a panel's end
  constexpr int kPad = 8;
  sn_val_.assign(static_cast<std::size_t>(slots) + kPad, 0.0);
  ld_val_.assign(2 * static_cast<std::size_t>(slots) + kPad, 0.0);
  // scratch: one column's update (factorize), or the rows below a
  // supernode for each of the solves' two right-hand sides
  sn_work_.assign(static_cast<std::size_t>(2 * (sn_max_rows_ + kPad)), 0.0);
}

namespace {

// Two doubles in one SSE2 register (GCC's and Clang's vector extension);
// loads and stores through memcpy, as the panels are not 16-byte aligned.
using Pair = double __attribute__((vector_size(16)));
inline Pair load_pair(const double* p) {
  Pair v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store_pair(double* p, Pair v) { std::memcpy(p, &v, sizeof v); }

// out[r] = sum over k < kn of a[r + k lda] b2[2k], r < len rounded up to a
// multiple of 4: a dense block times a vector, b2 holding each coefficient
// twice.  The sum over k runs in registers, four rows at a time; the rows
// past len read whatever follows in the panel storage (padded at its end)
// and their sums are dropped.  Every row sums in the same order.
void block_times_vector(const double* a, int lda, const double* b2, int kn, int len, double* out) {
  for (int r = 0; r < len; r += 4) {
    Pair s0 = {0.0, 0.0}, s1 = {0.0, 0.0};
    const double* ar = a + r;
    for (int k = 0; k < kn; ++k) {
      const Pair bk = load_pair(b2 + 2 * k);
      s0 += load_pair(ar) * bk;
      s1 += load_pair(ar + 2) * bk;
      ar += lda;
    }
    store_pair(out + r, s0);
    store_pair(out + r + 2, s1);
  }
}

// The same for two coefficient vectors at once (two target columns), each
// row of a loaded once for both.
void block_times_two_vectors(const double* a, int lda, const double* b2, const double* c2, int kn, int len,
                             double* out_b, double* out_c) {
  for (int r = 0; r < len; r += 4) {
    Pair s0 = {0.0, 0.0}, s1 = {0.0, 0.0}, t0 = {0.0, 0.0}, t1 = {0.0, 0.0};
    const double* ar = a + r;
    for (int k = 0; k < kn; ++k) {
      const Pair bk = load_pair(b2 + 2 * k), ck = load_pair(c2 + 2 * k);
      const Pair a0 = load_pair(ar), a1 = load_pair(ar + 2);
      s0 += a0 * bk;
      s1 += a1 * bk;
      t0 += a0 * ck;
      t1 += a1 * ck;
      ar += lda;
    }
    store_pair(out_b + r, s0);
    store_pair(out_b + r + 2, s1);
    store_pair(out_c + r, t0);
    store_pair(out_c + r + 2, t1);
  }
}

// out[q][r] = sum over k < kn of a[r + k lda] x[q][first + k] for R
// vectors, r < len rounded up to a multiple of 2 (the solves' product of the
// rows below a supernode's diagonal block with its unknowns)
template <int R>
void block_times_vectors(const double* a, int lda, double* const (&x)[R], int first, int kn, int len, double* (&out)[R]) {
  for (int r = 0; r < len; r += 2) {
    Pair s[R];
    for (int q = 0; q < R; ++q) s[q] = Pair{0.0, 0.0};
    const double* ar = a + r;
    for (int k = 0; k < kn; ++k) {
      const Pair ak = load_pair(ar);
      for (int q = 0; q < R; ++q) {
        const double xk = x[q][first + k];
        s[q] += ak * Pair{xk, xk};
      }
      ar += lda;
    }
    for (int q = 0; q < R; ++q) store_pair(out[q] + r, s[q]);
  }
}

// v[q] = sum over r < len of a[r] g[q][r], for R vectors
template <int R>
void dots(const double* a, double* const (&g)[R], int len, double (&v)[R]) {
  Pair s[R];
  for (int q = 0; q < R; ++q) s[q] = Pair{0.0, 0.0};
  int r = 0;
  for (; r + 2 <= len; r += 2) {
    const Pair ar = load_pair(a + r);
    for (int q = 0; q < R; ++q) s[q] += ar * load_pair(g[q] + r);
  }
  for (int q = 0; q < R; ++q) {
    v[q] = s[q][0] + s[q][1];
    if (r < len) v[q] += a[r] * g[q][r];
  }
}

}  // namespace

// Column by column of each supernode: its descendants' updates (left-looking,
// in ascending order of source), then the dense LDL^T of the panel.  Each
// panel keeps L D beside L: a column of L D is the column before its
// division by D_cc, and it is what both kinds of update multiply by.
bool SparseLdl::factorize_supernodal(std::span<const double> values) {
  double* const lx = sn_val_.data();
  double* const ldx = ld_val_.data();
  std::fill(sn_val_.begin(), sn_val_.end(), 0.0);
  for (std::size_t p = 0; p < values.size(); ++p) lx[a_dst_[p]] = values[p];
  double* const d_inv = d_inv_.data();
  double* const acc = sn_work_.data();  // two columns' updates
  double* const acc2 = acc + sn_max_rows_ + 8;
  double min_abs = std::numeric_limits<double>::infinity();
  const int ns = static_cast<int>(sn_col_.size()) - 1;
  for (int s = 0; s < ns; ++s) {
    const int f = sn_col_[s], w = sn_col_[s + 1] - f;
    const int m = sn_row_ptr_[s + 1] - sn_row_ptr_[s];
    double* const panel = lx + sn_val_ptr_[s];
    double* const ld_panel = ldx + 2 * static_cast<std::size_t>(sn_val_ptr_[s]);

    // L(s-rows, s-cols) -= L(s-rows, d) D_d L(s-cols, d)^T for each descendant d
    for (int u = upd_ptr_[s]; u < upd_ptr_[s + 1]; ++u) {
      const Update& up = upd_[u];
      const int sw = sn_col_[up.src + 1] - sn_col_[up.src];
      const int s0 = sn_row_ptr_[up.src], sm = sn_row_ptr_[up.src + 1] - s0;
      const double* const src = lx + sn_val_ptr_[up.src];
      const double* const ld_src = ldx + 2 * static_cast<std::size_t>(sn_val_ptr_[up.src]);
      // target column c = source row i; rows from i down (the lower part),
      // two target columns at a time when there are two
      const int* const map0 = upd_map_.data() + up.map - up.first;  // map0[i]: target row of source row i
      for (int i = up.first; i < up.last; i += 2) {
        const int len = sm - i;
        const int* const map = map0 + i;
        double* const target = panel + map[0] * m;  // a target row within its columns is its column
        if (i + 1 < up.last) {
          block_times_two_vectors(src + i, sm, ld_src + 2 * i * sw, ld_src + 2 * (i + 1) * sw, sw, len, acc, acc2);
          double* const target1 = panel + map[1] * m;
          target[map[0]] -= acc[0];
          for (int r = 1; r < len; ++r) {
            target[map[r]] -= acc[r];
            target1[map[r]] -= acc2[r];
          }
        } else {
          block_times_vector(src + i, sm, ld_src + 2 * i * sw, sw, len, acc);
          for (int r = 0; r < len; ++r) target[map[r]] -= acc[r];
        }
      }
    }

    // dense left-looking LDL^T of the panel; L_rc = y_r / D_cc as up-looking
    for (int c = 0; c < w; ++c) {
      double* const pc = panel + c * m;
      if (c > 0) {
        block_times_vector(panel + c, m, ld_panel + 2 * c * w, c, m - c, acc);
        for (int r = 0; r < m - c; ++r) pc[c + r] -= acc[r];
      }
      const double dc = pc[c];
      if (dc == 0.0 || !std::isfinite(dc)) {
        bad_pivot_ = f + c;
        return false;
      }
      const double inv = 1.0 / dc;
      d_inv[f + c] = inv;
      min_abs = std::min(min_abs, std::abs(dc));
      for (int r = c; r < m; ++r) {
        double* const ld_rc = ld_panel + 2 * (r * w + c);
        ld_rc[0] = ld_rc[1] = pc[r];
        pc[r] *= inv;
      }
    }
  }
  min_abs_pivot_ = n_ > 0 ? min_abs : 0.0;
  return true;
}

// L z = b by supernodes (the diagonal block's triangle, then the rows below
// as one dense product scattered), D, then L^T x = z backwards with the rows
// below gathered once per supernode; R right-hand sides in one pass over L.
template <int R>
void SparseLdl::solve_supernodal(double* const (&x)[R]) {
  const double* const lx = sn_val_.data();
  const int stride = sn_max_rows_ + 8;  // scratch per right-hand side (build_supernodes)
  double* const work = sn_work_.data();
  const int* const rows = sn_row_.data();
  const int ns = static_cast<int>(sn_col_.size()) - 1;
  for (int s = 0; s < ns; ++s) {
    const int f = sn_col_[s], w = sn_col_[s + 1] - f;
    const int r0 = sn_row_ptr_[s], m = sn_row_ptr_[s + 1] - r0, below = m - w;
    const double* const panel = lx + sn_val_ptr_[s];
    for (int c = 0; c < w; ++c) {
      const double* const pc = panel + c * m;
      double xc[R];
      for (int q = 0; q < R; ++q) xc[q] = x[q][f + c];
      for (int r = c + 1; r < w; ++r)
        for (int q = 0; q < R; ++q) x[q][f + r] -= pc[r] * xc[q];
    }
    if (below == 0) continue;
    double* acc[R];
    for (int q = 0; q < R; ++q) acc[q] = work + q * stride;
    block_times_vectors<R>(panel + w, m, x, f, w, below, acc);
    const int* const ri = rows + r0 + w;
    for (int r = 0; r < below; ++r)
      for (int q = 0; q < R; ++q) x[q][ri[r]] -= acc[q][r];
  }
  for (int q = 0; q < R; ++q)
    for (int j = 0; j < n_; ++j) x[q][j] *= d_inv_[j];
  for (int s = ns - 1; s >= 0; --s) {
    const int f = sn_col_[s], w = sn_col_[s + 1] - f;
    const int r0 = sn_row_ptr_[s], m = sn_row_ptr_[s + 1] - r0, below = m - w;
    const double* const panel = lx + sn_val_ptr_[s];
    const int* const ri = rows + r0 + w;
    double* g[R];
    for (int q = 0; q < R; ++q) g[q] = work + q * stride;
    for (int r = 0; r < below; ++r)
      for (int q = 0; q < R; ++q) g[q][r] = x[q][ri[r]];
    for (int c = w - 1; c >= 0; --c) {
      const double* const pc = panel + c * m;
      double v[R];
      dots<R>(pc + w, g, below, v);
      for (int q = 0; q < R; ++q) {
        double xv = x[q][f + c] - v[q];
        for (int r = c + 1; r < w; ++r) xv -= pc[r] * x[q][f + r];
        x[q][f + c] = xv;
      }
    }
  }
}

template void SparseLdl::solve_supernodal<1>(double* const (&)[1]);
template void SparseLdl::solve_supernodal<2>(double* const (&)[2]);

}  // namespace motive::detail
