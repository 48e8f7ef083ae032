// SparseLdl against Eigen's dense solvers: random sparse SPD matrices, the KKT
// matrix of a chain of bodies, KKT matrices shaped like the kernel's vehicles
// (vehicle_kkt_patterns.h), supernodes of every width, pivot failures, the
// two-thread split (bitwise the same with and without a team) and the
// no-allocation promise.
#include "sparse_ldl.h"
#include "vehicle_kkt_patterns.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

// every allocation of this test program passes through here, so a test can
// check that a span of code makes none; delete is replaced too so the pair
// stays consistent under sanitizers; all are kept out of line so GCC does not
// pair an inlined malloc() or free() with operator new or delete
// (-Wmismatched-new-delete)
namespace {
std::atomic<std::size_t> g_allocations{0};
}  // namespace

[[gnu::noinline]] void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace motive::detail {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// upper triangle of a dense symmetric matrix in compressed columns: its
// nonzeros plus the whole diagonal
struct UpperCsc {
  int n = 0;
  std::vector<int> col_ptr{0}, row;
  std::vector<double> val;
};

UpperCsc to_upper_csc(const MatrixXd& a) {
  UpperCsc m;
  m.n = static_cast<int>(a.rows());
  for (int k = 0; k < m.n; ++k) {
    for (int i = 0; i <= k; ++i) {
      if (a(i, k) != 0.0 || i == k) {
        m.row.push_back(i);
        m.val.push_back(a(i, k));
      }
    }
    m.col_ptr.push_back(static_cast<int>(m.row.size()));
  }
  return m;
}

// strictly lower nonzeros of L by symbolic Gaussian elimination (an
// independent check of the etree-based counts)
std::size_t symbolic_nnz_l(const MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  std::vector<std::vector<char>> nz(n, std::vector<char>(n, 0));
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i < n; ++i) nz[j][i] = a(i, j) != 0.0;
  std::size_t count = 0;
  std::vector<int> rows;
  for (int k = 0; k < n; ++k) {
    rows.clear();
    for (int i = k + 1; i < n; ++i)
      if (nz[k][i]) rows.push_back(i);
    count += rows.size();
    for (std::size_t s = 0; s < rows.size(); ++s)
      for (std::size_t t = s + 1; t < rows.size(); ++t) nz[rows[s]][rows[t]] = 1;
  }
  return count;
}

// random sparse SPD matrix: symmetric off-diagonals of density ~ degree / n,
// made diagonally dominant
MatrixXd random_sparse_spd(int n, double degree, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), d(0.1, 2.0);
  std::bernoulli_distribution keep(std::min(1.0, degree / n));
  MatrixXd a = MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i < n; ++i)
      if (keep(rng)) a(i, j) = a(j, i) = u(rng);
  for (int i = 0; i < n; ++i) a(i, i) = a.row(i).cwiseAbs().sum() + d(rng);
  return a;
}

double rel_residual(const MatrixXd& a, const VectorXd& x, const VectorXd& b) {
  return (a * x - b).norm() / b.norm();
}

VectorXd sparse_solve(SparseLdl& ldl, const VectorXd& b) {
  VectorXd x = b;
  ldl.solve(std::span<double>(x.data(), static_cast<std::size_t>(x.size())));
  return x;
}

TEST(SparseLdl, RandomSparseSpdMatchesDenseLdlt) {
  std::mt19937 rng(849);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 1; n <= 200; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const MatrixXd a = random_sparse_spd(n, 1.0 + n % 7, rng);
    const UpperCsc m = to_upper_csc(a);
    SparseLdl ldl;
    ldl.analyze(m.n, m.col_ptr, m.row);
    ASSERT_EQ(ldl.size(), n);
    EXPECT_EQ(ldl.nnz_L(), symbolic_nnz_l(a));
    ASSERT_TRUE(ldl.factorize(m.val));
    EXPECT_EQ(ldl.bad_pivot(), -1);
    EXPECT_GT(ldl.min_abs_pivot(), 0.0);

    const VectorXd b = VectorXd::NullaryExpr(n, [&] { return u(rng); });
    const VectorXd x = sparse_solve(ldl, b);
    const VectorXd x_ref = a.ldlt().solve(b);
    EXPECT_LT(rel_residual(a, x, b), 1e-10);
    EXPECT_LT((x - x_ref).norm() / x_ref.norm(), 1e-10);
  }
}

// KKT matrix [H B^T; B -eps I] of a chain of rigid bodies: 6x6 SPD blocks of
// H, a 5-row joint to ground on body 0 and a 5-row joint between consecutive
// bodies, each joint's rows ordered right after the later body it touches
struct ChainKkt {
  MatrixXd a;
  int n_constraints = 0;
};

ChainKkt chain_kkt(int bodies, double eps, std::mt19937& rng) {
  constexpr int kRows = 5;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random_block = [&](int r, int c) { return MatrixXd(MatrixXd::NullaryExpr(r, c, [&] { return u(rng); })); };
  const int n = bodies * (6 + kRows);
  ChainKkt kkt{MatrixXd::Zero(n, n), bodies * kRows};
  std::vector<int> body_at(bodies);
  int next = 0;
  for (int b = 0; b < bodies; ++b) {
    body_at[b] = next;
    const MatrixXd r = random_block(6, 6);
    kkt.a.block(next, next, 6, 6) = r.transpose() * r + 0.5 * MatrixXd::Identity(6, 6);
    next += 6;
    // joint b: ground to body 0, else body b-1 to body b
    const int c = next;
    for (int side = (b == 0 ? 1 : 0); side < 2; ++side) {
      const int q = body_at[b - 1 + side];
      const MatrixXd jac = random_block(kRows, 6);
      kkt.a.block(c, q, kRows, 6) = jac;
      kkt.a.block(q, c, 6, kRows) = jac.transpose();
    }
    kkt.a.block(c, c, kRows, kRows) = -eps * MatrixXd::Identity(kRows, kRows);
    next += kRows;
  }
  return kkt;
}

TEST(SparseLdl, ChainKktMatchesDensePartialPivLu) {
  std::mt19937 rng(2005);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int bodies : {1, 2, 5, 19}) {
    SCOPED_TRACE("bodies = " + std::to_string(bodies));
    const ChainKkt kkt = chain_kkt(bodies, 1e-10, rng);
    const UpperCsc m = to_upper_csc(kkt.a);
    const int n = m.n;
    SparseLdl ldl;
    ldl.analyze(n, m.col_ptr, m.row);
    EXPECT_EQ(ldl.nnz_L(), symbolic_nnz_l(kkt.a));
    ASSERT_TRUE(ldl.factorize(m.val));
    EXPECT_EQ(ldl.bad_pivot(), -1);

    const VectorXd b = VectorXd::NullaryExpr(n, [&] { return u(rng); });
    const VectorXd x = sparse_solve(ldl, b);
    const VectorXd x_ref = kkt.a.partialPivLu().solve(b);
    EXPECT_LT(rel_residual(kkt.a, x, b), 1e-10);
    EXPECT_LT((x - x_ref).norm() / x_ref.norm(), 1e-10);

    // refactorize on the same pattern with new values (the step-loop use)
    const ChainKkt kkt2 = chain_kkt(bodies, 1e-10, rng);
    const UpperCsc m2 = to_upper_csc(kkt2.a);
    ASSERT_EQ(m2.row, m.row);
    ASSERT_TRUE(ldl.factorize(m2.val));
    const VectorXd x2 = sparse_solve(ldl, b);
    EXPECT_LT(rel_residual(kkt2.a, x2, b), 1e-10);
  }
}

// KKT matrix of a hub body carrying `legs` chains of `per_leg` bodies (a
// vehicle's chassis and its corners): each leg's bodies and joints first,
// the hub last, so the elimination tree has one subtree a leg.
MatrixXd star_kkt(int legs, int per_leg, std::mt19937& rng) {
  constexpr int kRows = 5;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random_block = [&](int r, int c) { return MatrixXd(MatrixXd::NullaryExpr(r, c, [&] { return u(rng); })); };
  const int n = (legs * per_leg + 1) * 6 + legs * per_leg * kRows;
  MatrixXd a = MatrixXd::Zero(n, n);
  const int hub = n - 6;
  auto spd = [&] {
    const MatrixXd r = random_block(6, 6);
    return MatrixXd(r.transpose() * r + 0.5 * MatrixXd::Identity(6, 6));
  };
  auto joint = [&](int c, int q0, int q1) {
    for (int q : {q0, q1}) {
      const MatrixXd jac = random_block(kRows, 6);
      a.block(c, q, kRows, 6) = jac;
      a.block(q, c, 6, kRows) = jac.transpose();
    }
    a.block(c, c, kRows, kRows) = -1e-10 * MatrixXd::Identity(kRows, kRows);
  };
  a.block(hub, hub, 6, 6) = spd();
  int next = 0;
  for (int leg = 0; leg < legs; ++leg) {
    int previous = -1;
    for (int b = 0; b < per_leg; ++b) {
      const int body = next;
      a.block(body, body, 6, 6) = spd();
      next += 6;
      if (previous >= 0) {
        joint(next, previous, body);
        next += kRows;
      }
      previous = body;
    }
    joint(next, previous, hub);  // the leg's last body to the hub
    next += kRows;
  }
  return a;
}

TEST(SparseLdl, SubtreeSplitSolvesTheSameWithAndWithoutATeam) {
  std::mt19937 rng(1990);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  {
    // a vehicle-sized tree is not worth splitting (sparse_ldl_split.cpp)
    const UpperCsc small = to_upper_csc(star_kkt(4, 6, rng));
    SparseLdl ldl;
    ldl.analyze(small.n, small.col_ptr, small.row);
    EXPECT_EQ(ldl.top_rows(), small.n);
    EXPECT_EQ(ldl.split_work_fraction(), 1.0);
  }
  const MatrixXd a = star_kkt(4, 20, rng);
  const UpperCsc m = to_upper_csc(a);
  SparseLdl serial, parallel;
  serial.analyze(m.n, m.col_ptr, m.row);
  parallel.analyze(m.n, m.col_ptr, m.row);
  // two legs a group, the hub and the legs' joints to it on top
  ASSERT_GT(serial.group_rows(0), 0);
  EXPECT_EQ(serial.group_rows(0), serial.group_rows(1));
  EXPECT_LT(serial.top_rows(), m.n / 8);
  EXPECT_EQ(serial.group_rows(0) + serial.group_rows(1) + serial.top_rows(), m.n);
  EXPECT_LT(serial.split_work_fraction(), 0.6);

  ThreadTeam team(2);
  ASSERT_TRUE(serial.factorize(m.val));
  ASSERT_TRUE(parallel.factorize(m.val, &team));
  EXPECT_EQ(serial.min_abs_pivot(), parallel.min_abs_pivot());
  const VectorXd b = VectorXd::NullaryExpr(m.n, [&] { return u(rng); });
  const VectorXd c = VectorXd::NullaryExpr(m.n, [&] { return u(rng); });
  const VectorXd x_ref = a.partialPivLu().solve(b), y_ref = a.partialPivLu().solve(c);
  const VectorXd x = sparse_solve(serial, b);
  EXPECT_LT(rel_residual(a, x, b), 1e-10);
  EXPECT_LT((x - x_ref).norm() / x_ref.norm(), 1e-10);
  VectorXd xp = b, yp = c;
  parallel.solve2(std::span<double>(xp.data(), xp.size()), std::span<double>(yp.data(), yp.size()), &team);
  EXPECT_LT((yp - y_ref).norm() / y_ref.norm(), 1e-10);
  for (int i = 0; i < m.n; ++i) ASSERT_EQ(x[i], xp[i]) << "row " << i;  // bitwise
  VectorXd xs = b;
  parallel.solve(std::span<double>(xs.data(), xs.size()), &team);
  for (int i = 0; i < m.n; ++i) ASSERT_EQ(x[i], xs[i]) << "row " << i;

  // a failing pivot inside a group and one in the top are both reported,
  // and the next factorization is unharmed
  std::vector<double> bad = m.val;
  bad[0] = std::nan("");  // row 0: the first leg's first body
  EXPECT_FALSE(parallel.factorize(bad, &team));
  EXPECT_EQ(parallel.bad_pivot(), 0);
  bad = m.val;
  bad.back() = std::nan("");  // the hub's last diagonal entry
  EXPECT_FALSE(parallel.factorize(bad, &team));
  EXPECT_EQ(parallel.bad_pivot(), m.n - 1);
  ASSERT_TRUE(parallel.factorize(m.val, &team));
  VectorXd again = b;
  parallel.solve(std::span<double>(again.data(), again.size()), &team);
  for (int i = 0; i < m.n; ++i) ASSERT_EQ(x[i], again[i]) << "row " << i;

  // the split passes allocate nothing either
  const std::size_t before = g_allocations.load();
  for (int repeat = 0; repeat < 3; ++repeat) {
    EXPECT_TRUE(parallel.factorize(m.val, &team));
    parallel.solve2(std::span<double>(xp.data(), xp.size()), std::span<double>(yp.data(), yp.size()), &team);
  }
  EXPECT_EQ(g_allocations.load() - before, 0u);
}

TEST(SparseLdl, RefusesZeroPivotAndReportsItsColumn) {
  // [1 1; 1 1] is singular: D_11 = 1 - 1 * 1 = 0
  const std::vector<int> col_ptr{0, 1, 3}, row{0, 0, 1};
  SparseLdl ldl;
  ldl.analyze(2, col_ptr, row);
  EXPECT_FALSE(ldl.factorize(std::vector<double>{1.0, 1.0, 1.0}));
  EXPECT_EQ(ldl.bad_pivot(), 1);
  EXPECT_EQ(ldl.min_abs_pivot(), 0.0);
  std::vector<double> rhs{1.0, 2.0};
  EXPECT_THROW(ldl.solve(rhs), std::logic_error);

  // a failure leaves the work arrays clean for the next factorization
  ASSERT_TRUE(ldl.factorize(std::vector<double>{1.0, 1.0, 2.0}));
  EXPECT_EQ(ldl.bad_pivot(), -1);
  EXPECT_EQ(ldl.min_abs_pivot(), 1.0);
  ldl.solve(rhs);  // [1 1; 1 2] x = [1 2]  ->  x = [0 1]
  EXPECT_NEAR(rhs[0], 0.0, 1e-15);
  EXPECT_NEAR(rhs[1], 1.0, 1e-15);

  // a non-finite pivot, and a column without a diagonal entry
  EXPECT_FALSE(ldl.factorize(std::vector<double>{std::nan(""), 1.0, 2.0}));
  EXPECT_EQ(ldl.bad_pivot(), 0);
  const std::vector<int> col_ptr3{0, 1, 1, 3}, row3{0, 0, 2};
  ldl.analyze(3, col_ptr3, row3);
  EXPECT_FALSE(ldl.factorize(std::vector<double>{2.0, 1.0, 3.0}));
  EXPECT_EQ(ldl.bad_pivot(), 1);
}

// dense symmetric matrix from an upper triangle in compressed columns
MatrixXd dense_from_upper(int n, const std::vector<int>& col_ptr, const std::vector<int>& row,
                          const std::vector<double>& val) {
  MatrixXd a = MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k)
    for (int p = col_ptr[k]; p < col_ptr[k + 1]; ++p) a(row[p], k) = a(k, row[p]) = val[p];
  return a;
}

// The kernel's vehicle-shaped KKT matrices in the kernel's own order (AMD,
// vehicle_kkt_patterns.h), eps 1e-9: the supernodal path (two and three
// axles) and the split path (the M113-sized track loops) against Eigen's
// dense LU with partial pivoting, an independent solver; the residual of
// both right-hand sides of solve2 and agreement of solve with solve2.
TEST(SparseLdl, VehicleShapedKktMatchesDenseLu) {
  struct Case {
    const char* name;
    test::KktModel::Assembled m;
    bool split;
  };
  std::vector<Case> cases;
  cases.push_back({"two axles", test::wheeled_kkt(2, 3), false});
  cases.push_back({"three axles", test::wheeled_kkt(3, 4), false});
  cases.push_back({"track loops of 63 shoes", test::tracked_kkt(63, 5), true});
  std::mt19937 rng(1993);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const int n = c.m.n;
    const MatrixXd a = dense_from_upper(n, c.m.col_ptr, c.m.row, c.m.val);
    SparseLdl ldl;
    ldl.analyze(n, c.m.col_ptr, c.m.row);
    EXPECT_EQ(ldl.top_rows() < n, c.split);
    ASSERT_TRUE(ldl.factorize(c.m.val));
    // the smallest pivot is one of the regularized equations' ~ -eps
    EXPECT_GT(ldl.min_abs_pivot(), 0.0);
    EXPECT_LT(ldl.min_abs_pivot(), 1e-6);
    const VectorXd b = VectorXd::NullaryExpr(n, [&] { return u(rng); });
    const VectorXd e = VectorXd::NullaryExpr(n, [&] { return u(rng); });
    Eigen::PartialPivLU<MatrixXd> lu(a);
    const VectorXd x_ref = lu.solve(b), y_ref = lu.solve(e);
    VectorXd x = b, y = e;
    ldl.solve2(std::span<double>(x.data(), x.size()), std::span<double>(y.data(), y.size()));
    // without pivoting, the element growth of a quasi-definite matrix's
    // LDL^T grows as |H| / eps (Gill, Saunders & Shinnerl, SIAM J. Matrix
    // Anal. Appl. 17(1), 1996): residuals relative to |A| |x|, bound 1e-8
    // for eps 1e-9 (the rows' scale is 1)
    const double scale_x = a.cwiseAbs().maxCoeff() * x_ref.cwiseAbs().maxCoeff();
    const double scale_y = a.cwiseAbs().maxCoeff() * y_ref.cwiseAbs().maxCoeff();
    EXPECT_LT((a * x - b).cwiseAbs().maxCoeff() / scale_x, 1e-8);
    EXPECT_LT((a * y - e).cwiseAbs().maxCoeff() / scale_y, 1e-8);
    EXPECT_LT((x - x_ref).norm() / x_ref.norm(), 1e-6);
    EXPECT_LT((y - y_ref).norm() / y_ref.norm(), 1e-6);
    const VectorXd x1 = sparse_solve(ldl, b);
    for (int i = 0; i < n; ++i) ASSERT_EQ(x1[i], x[i]) << "row " << i;  // solve == solve2, bitwise
  }
}

// Pivot failures in the supernodal path: a NaN diagonal early, in the middle
// and last is reported at its column; a diagonal set so that the pivot is
// zero in exact arithmetic either fails there or leaves a pivot at rounding
// level; the factor then recovers.
TEST(SparseLdl, SupernodalPivotFailuresNameTheirColumn) {
  const test::KktModel::Assembled m = test::wheeled_kkt(2, 8);
  const MatrixXd a = dense_from_upper(m.n, m.col_ptr, m.row, m.val);
  SparseLdl ldl;
  ldl.analyze(m.n, m.col_ptr, m.row);
  ASSERT_EQ(ldl.top_rows(), m.n);  // not split
  ASSERT_TRUE(ldl.factorize(m.val));
  // the pivots are those of a dense LDL^T in the same order: D_jj is the
  // Schur complement a_jj - a_j^T A_11^-1 a_j, up to rounding of the size of
  // L D L^T's entries: an equation eliminated before its coordinates (pivot
  // -eps, eps = 1e-9) makes them ~1/eps times the matrix's (the penalty's),
  // so u / eps ~ 1e-7 of the terms
  for (int j : {3, m.n / 2, m.n - 1}) {
    const MatrixXd a11 = a.topLeftCorner(j, j);
    const VectorXd aj = a.col(j).head(j);
    const double coupling = aj.dot(a11.partialPivLu().solve(aj));
    EXPECT_NEAR(ldl.pivot(j), a(j, j) - coupling, 1e-7 * (std::abs(a(j, j)) + std::abs(coupling)) + 1e-12)
        << "column " << j;
  }
  // D_jj = a_jj - a_j^T A_11^-1 a_j with A_11 the leading j x j block (the
  // Schur complement, from Eigen's dense LU): a_jj := a_j^T A_11^-1 a_j
  // makes the j-th pivot vanish up to rounding.
  for (int j : {3, m.n / 2, m.n - 1}) {
    SCOPED_TRACE("column " + std::to_string(j));
    std::vector<double> bad = m.val;
    // the diagonal's slot: the last of column j (rows ascend, diagonal present)
    const int diag = m.col_ptr[j + 1] - 1;
    ASSERT_EQ(m.row[diag], j);
    bad[diag] = std::nan("");
    EXPECT_FALSE(ldl.factorize(bad));
    EXPECT_EQ(ldl.bad_pivot(), j);
    EXPECT_EQ(ldl.min_abs_pivot(), 0.0);
    EXPECT_THROW(sparse_solve(ldl, VectorXd::Ones(m.n)), std::logic_error);
    if (j > 0) {
      const MatrixXd a11 = a.topLeftCorner(j, j);
      const VectorXd aj = a.col(j).head(j);
      bad[diag] = aj.dot(a11.partialPivLu().solve(aj));
      const bool ok = ldl.factorize(bad);
      if (ok) {
        // rounding as above, ~1e-7 of the terms (a_jj := the coupling)
        EXPECT_LT(std::abs(ldl.pivot(j)), 2e-7 * std::abs(bad[diag]) + 1e-12);
        EXPECT_LE(ldl.min_abs_pivot(), std::abs(ldl.pivot(j)));
      } else {
        EXPECT_EQ(ldl.bad_pivot(), j);
      }
    }
  }
  // recovers
  ASSERT_TRUE(ldl.factorize(m.val));
  EXPECT_EQ(ldl.bad_pivot(), -1);
  const VectorXd b = VectorXd::Ones(m.n);
  const VectorXd x = sparse_solve(ldl, b);
  EXPECT_LT((a * x - b).cwiseAbs().maxCoeff() / (a.cwiseAbs().maxCoeff() * x.cwiseAbs().maxCoeff()), 1e-8);
}

// Supernodes of every width from 1 to 40 (dense diagonal blocks chained by a
// few couplings, so relaxed and fundamental supernodes of many sizes and
// update maps of every offset occur), against dense LDLT: the vector kernels'
// remainders of 1, 2 and 3 rows.
TEST(SparseLdl, BlocksOfEveryWidthMatchDenseLdlt) {
  std::mt19937 rng(989);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int width = 1; width <= 40; ++width) {
    SCOPED_TRACE("width " + std::to_string(width));
    const int blocks = 4, n = blocks * width + 3;
    MatrixXd a = MatrixXd::Zero(n, n);
    for (int b = 0; b < blocks; ++b) {
      const MatrixXd r = MatrixXd::NullaryExpr(width, width, [&] { return u(rng); });
      a.block(b * width, b * width, width, width) = r.transpose() * r + MatrixXd::Identity(width, width);
      // each block couples to one of the three last rows, and to the next block's first row
      const int hub = blocks * width + b % 3;
      for (int i = 0; i < width; i += 2) a(hub, b * width + i) = a(b * width + i, hub) = u(rng);
      if (b + 1 < blocks) a((b + 1) * width, b * width + width - 1) = a(b * width + width - 1, (b + 1) * width) = u(rng);
    }
    for (int h = blocks * width; h < n; ++h) a(h, h) = a.row(h).cwiseAbs().sum() + 1.0;
    const UpperCsc m = to_upper_csc(a);
    SparseLdl ldl;
    ldl.analyze(m.n, m.col_ptr, m.row);
    EXPECT_EQ(ldl.nnz_L(), symbolic_nnz_l(a));
    ASSERT_TRUE(ldl.factorize(m.val));
    const VectorXd b = VectorXd::NullaryExpr(n, [&] { return u(rng); });
    const VectorXd x = sparse_solve(ldl, b);
    const VectorXd x_ref = a.ldlt().solve(b);
    EXPECT_LT(rel_residual(a, x, b), 1e-12);
    EXPECT_LT((x - x_ref).norm() / x_ref.norm(), 1e-12);
    // the smallest |D_kk| against dense Gaussian elimination in the same
    // order without pivoting (the matrix may be indefinite)
    MatrixXd g = a;
    double min_pivot = std::numeric_limits<double>::infinity();
    for (int k = 0; k < n; ++k) {
      min_pivot = std::min(min_pivot, std::abs(g(k, k)));
      for (int i = k + 1; i < n; ++i)
        for (int j = k + 1; j < n; ++j) g(i, j) -= g(i, k) * g(k, j) / g(k, k);
    }
    EXPECT_NEAR(ldl.min_abs_pivot(), min_pivot, 1e-12 * min_pivot);
  }
}

TEST(SparseLdl, RejectsMalformedPatterns) {
  SparseLdl ldl;
  const std::vector<int> cp{0, 1, 3};
  EXPECT_THROW(ldl.analyze(2, cp, std::vector<int>{0, 1, 0}), std::invalid_argument);  // unsorted
  EXPECT_THROW(ldl.analyze(2, cp, std::vector<int>{1, 0, 1}), std::invalid_argument);  // lower
  EXPECT_THROW(ldl.analyze(2, cp, std::vector<int>{0, 0}), std::invalid_argument);     // short
  EXPECT_THROW(ldl.analyze(3, cp, std::vector<int>{0, 0, 1}), std::invalid_argument);  // n
  ldl.analyze(2, cp, std::vector<int>{0, 0, 1});
  EXPECT_THROW(ldl.factorize(std::vector<double>{1.0, 2.0}), std::invalid_argument);

  // the empty matrix is fine
  ldl.analyze(0, std::vector<int>{0}, std::vector<int>{});
  EXPECT_TRUE(ldl.factorize(std::vector<double>{}));
  ldl.solve(std::span<double>{});
  EXPECT_EQ(ldl.nnz_L(), 0u);
}

// The kernel's path: the matrix assembled in the factor's own layout
// (layout_slots) and handed over by swapping, on one thread and split on a
// team: the factor and the solutions bitwise those of factorize() from the
// compressed columns; the vector comes back of the layout's size, and a
// vector of another size is refused.
TEST(SparseLdl, TheLayoutPathIsBitwiseTheCompressedColumnsPath) {
  for (const test::KktModel::Assembled& m : {test::wheeled_kkt(2, 12), test::tracked_kkt(63, 4)}) {
    SparseLdl a, b;
    a.analyze(m.n, m.col_ptr, m.row);
    b.analyze(m.n, m.col_ptr, m.row);
    ThreadTeam team(2);
    ASSERT_TRUE(a.factorize(m.val, &team));
    std::vector<double> layout(b.layout_size(), 0.0);
    ASSERT_EQ(b.layout_slots().size(), m.val.size());
    for (std::size_t p = 0; p < m.val.size(); ++p) layout[b.layout_slots()[p]] = m.val[p];
    ASSERT_TRUE(b.factorize_layout(layout, &team));
    EXPECT_EQ(layout.size(), b.layout_size());
    VectorXd xa(m.n), xb(m.n);
    for (int i = 0; i < m.n; ++i) xa[i] = xb[i] = std::sin(0.7 * i) + 0.1;
    a.solve(std::span<double>(xa.data(), m.n), &team);
    b.solve(std::span<double>(xb.data(), m.n), &team);
    for (int i = 0; i < m.n; ++i) ASSERT_EQ(xa[i], xb[i]) << "row " << i;
    for (int j = 0; j < m.n; j += 7) ASSERT_EQ(a.pivot(j), b.pivot(j)) << "row " << j;
    // again, from the vector that came back (refilled as the kernel does)
    std::fill(layout.begin(), layout.end(), 0.0);
    for (std::size_t p = 0; p < m.val.size(); ++p) layout[b.layout_slots()[p]] = m.val[p];
    ASSERT_TRUE(b.factorize_layout(layout));
    for (int i = 0; i < m.n; ++i) xb[i] = std::sin(0.7 * i) + 0.1;
    b.solve(std::span<double>(xb.data(), m.n));
    for (int i = 0; i < m.n; ++i) ASSERT_EQ(xa[i], xb[i]) << "row " << i;
    std::vector<double> wrong(b.layout_size() + 1, 0.0);
    EXPECT_THROW(b.factorize_layout(wrong), std::invalid_argument);
  }
}

TEST(SparseLdl, FactorizeAndSolveDoNotAllocate) {
  std::mt19937 rng(31);
  const ChainKkt kkt = chain_kkt(19, 1e-10, rng);
  const UpperCsc m = to_upper_csc(kkt.a);
  SparseLdl ldl;
  ldl.analyze(m.n, m.col_ptr, m.row);
  VectorXd x = VectorXd::Ones(m.n);
  const std::span<double> rhs(x.data(), static_cast<std::size_t>(x.size()));

  std::vector<double> layout(ldl.layout_size(), 0.0);
  for (std::size_t p = 0; p < m.val.size(); ++p) layout[ldl.layout_slots()[p]] = m.val[p];
  const std::size_t before = g_allocations.load();
  bool ok = true;
  for (int repeat = 0; repeat < 3; ++repeat) {
    ok = ldl.factorize(m.val) && ok;
    ldl.solve(rhs);
  }
  ok = ldl.factorize_layout(layout) && ok;  // a swap: no allocation either
  ldl.solve(rhs);
  const std::size_t after = g_allocations.load();
  EXPECT_TRUE(ok);
  EXPECT_EQ(after - before, 0u);

  // the counter does see allocations
  const std::size_t probe = g_allocations.load();
  void* p = ::operator new(24);
  EXPECT_EQ(g_allocations.load(), probe + 1);
  ::operator delete(p);
}

}  // namespace
}  // namespace motive::detail
